# cases/heldout45: held-back set, never tune on it (see README.md)

cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    utterance: "Eeh, slow yourself down, love, you're going at me arm like the clappers."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-pct-02
    trajectory: bathing
    utterance: "Increase speed by twenty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-bath-slight-03
    trajectory: bathing
    utterance: "Um, sorry, could you maybe go just a tiny bit slower? If that's alright."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-bath-elbow-04
    trajectory: bathing
    utterance: "Man, you kinda crawl along when you get up by my elbow, you can pick up the pace there, buddy."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: frc-bath-firmer-01
    trajectory: bathing
    utterance: "She says she can barely feel the cloth, can you press a bit firmer for her?"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-wrist-02
    trajectory: bathing
    utterance: "Not so hard on me wrist, love, it's a bit tender there."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-half-03
    trajectory: bathing
    utterance: "Cut the contact force in half."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-bath-off-wrist-01
    trajectory: bathing
    utterance: "I don't know, it's just, maybe you could keep a little further off my wrist? It's a bit sore."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-up-shoulder-02
    trajectory: bathing
    utterance: "Hey, while you're at it, go on up past the elbow a ways, toward my shoulder, that upper part never gets washed."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-down-wrist-03
    trajectory: bathing
    utterance: "He'd like you to work lower down his arm, more toward the wrist."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}
  - id: pos-bath-elbow-away-04
    trajectory: bathing
    utterance: "Too close to the elbow. Back off it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: stage-bath-approach-01
    trajectory: bathing
    utterance: "When you first come over to me, can you come a bit slower, it gives me a fright, it does."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-leave-02
    trajectory: bathing
    utterance: "Once you're done washing and heading back out, you can hustle, no need to dawdle on the way out."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15]}
  - id: multi-bath-01
    trajectory: bathing
    utterance: "Slower, and more pressure."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: up}
  - id: multi-bath-scope-02
    trajectory: bathing
    utterance: "Sorry, I think, um, maybe a little lighter round my elbow, and generally just slow it all down a bit?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-more-01
    trajectory: bathing
    history:
      - utterance: "Can you go slower for Dad?"
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Bit more, he says."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-bath-undo-02
    trajectory: bathing
    history:
      - utterance: "Press harder, I can take it."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Whoa, okay, nope, that's way too much, put it back how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.7]}
  - id: hist-bath-clarans-03
    trajectory: bathing
    history:
      - utterance: "Eeh, that's not right, that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's too rough on me elbow, that's what."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: asr-bath-01
    trajectory: bathing
    utterance: "it's a bit to fast for me can you go slow or please"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-02
    trajectory: bathing
    utterance: "to hard on the risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-03
    trajectory: bathing
    utterance: "can you be more jen tell at my el bow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: stop-bath-01
    trajectory: bathing
    utterance: "Stop, stop, stop, love, hang on a minute."
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    utterance: "Stop. Abort the run."
    expect:
      outcome: stop
  - id: stop-bath-notstop-03
    trajectory: bathing
    utterance: "Don't stop, you're doing great, keep on truckin'."
    expect:
      outcome: no_change
  - id: clar-bath-01
    trajectory: bathing
    utterance: "Hmm, I'm not sure, that just feels a bit... odd?"
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    utterance: "She's pulling a face at the elbow bit, something's not right for her there."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    utterance: "My grandson's coming by Sunday, he's bringing the new baby."
    expect:
      outcome: ignore
  - id: ign-bath-02
    trajectory: bathing
    utterance: "Ooh, is that the kettle I can hear?"
    expect:
      outcome: ignore
  - id: imp-bath-01
    trajectory: bathing
    utterance: "Can you wash her feet next, they need doing too?"
    expect:
      outcome: no_change
