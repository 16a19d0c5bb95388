# cases/heldout21: held-back set, never tune on it (see README.md)

cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    utterance: "Could you slow down a touch, love? It's all a bit quick for me."
    expect:
      outcome: change
      velocity: {at: "all", factor: [0.6, 0.95]}
  - id: vel-bath-faster-02
    trajectory: bathing
    utterance: "You can get a move on, we'll be here all day at this rate."
    expect:
      outcome: change
      velocity: {at: "all", factor: "up"}
  - id: vel-bath-elbow-03
    trajectory: bathing
    utterance: "Take your time going over the elbow, it's a bit stiff."
    expect:
      outcome: change
      velocity: {at: {near: "left elbow"}, factor: "down", unchanged: {near: "left wrist"}}
  - id: frc-bath-harder-01
    trajectory: bathing
    utterance: "I can hardly feel the flannel, you can press harder than that."
    expect:
      outcome: change
      force: {at: "all", factor: "up"}
  - id: frc-bath-wrist-02
    trajectory: bathing
    utterance: "My wrist's a bit tender today, don't press so hard there."
    expect:
      outcome: change
      force: {at: {near: "left wrist"}, factor: "down", unchanged: {near: "left elbow"}}
  - id: frc-bath-elbow-03
    trajectory: bathing
    utterance: "The skin round my elbow gets awfully dry, give it a firmer rub there."
    expect:
      outcome: change
      force: {at: {near: "left elbow"}, factor: "up", unchanged: {near: "left wrist"}}
  - id: frc-bath-rough-04
    trajectory: bathing
    utterance: "That's far too rough, dear, you'll have my skin off."
    expect:
      outcome: change
      force: {at: "all", factor: [0.33, 0.56]}
  - id: pos-bath-wrist-01
    trajectory: bathing
    utterance: "Keep off my wrist a bit, I've got a plaster on it."
    expect:
      outcome: change
      position: {at: {near: "left wrist"}, away_from: "left wrist"}
  - id: pos-bath-shoulder-02
    trajectory: bathing
    utterance: "Could you carry on past my elbow and wash up towards the shoulder as well?"
    expect:
      outcome: change
      position: {at: {near: "left elbow"}, toward: "left shoulder"}
  - id: stage-bath-approach-01
    trajectory: bathing
    utterance: "You come at me a bit quick at the start, slow down on the way in."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: "down", unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-leave-02
    trajectory: bathing
    utterance: "When you've finished, you can go back to your spot a good bit quicker."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: "up", unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-01
    trajectory: bathing
    utterance: "Slow down and be a little gentler with me."
    expect:
      outcome: change
      velocity: {at: "all", factor: "down"}
      force: {at: "all", factor: [0.6, 0.95]}
  - id: multi-bath-02
    trajectory: bathing
    utterance: "A bit quicker overall, and you can scrub firmer round my elbow."
    expect:
      outcome: change
      velocity: {at: "all", factor: [1.05, 1.6]}
      force: {at: {near: "left elbow"}, factor: "up", unchanged: {near: "left wrist"}}
  - id: hist-bath-more-01
    trajectory: bathing
    history:
      - utterance: "Gentler, please."
        reply: "global:\n    force: 1/2.0\nI'm being gentler."
    utterance: "Mm, still a bit much. Just a touch lighter again."
    expect:
      outcome: change
      force: {at: "all", factor: [0.6, 0.95]}
  - id: hist-bath-undo-02
    trajectory: bathing
    history:
      - utterance: "Press harder around my elbow."
        reply: "left elbow:\n    force: 2.0\nI'm pressing harder at your elbow."
    utterance: "No, put it back the way it was, that's too much."
    expect:
      outcome: change
      force: {at: {near: "left elbow"}, factor: [0.45, 0.6], unchanged: {near: "left wrist"}}
  - id: hist-bath-clar-03
    trajectory: bathing
    history:
      - utterance: "Ooh, that's not very nice on my elbow."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
    utterance: "You're scrubbing it harder than I'd like, dear."
    expect:
      outcome: change
      force: {at: {near: "left elbow"}, factor: "down", unchanged: {near: "left wrist"}}
  - id: hist-bath-meant-04
    trajectory: bathing
    history:
      - utterance: "Slow down at my wrist."
        reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down at your wrist."
    utterance: "Oh, sorry, I got muddled, it was my elbow I meant, not the wrist."
    expect:
      outcome: change
      velocity: {at: {near: "left elbow"}, factor: "down"}
  - id: asr-bath-01
    trajectory: bathing
    utterance: "could you press a little hard or on the elbow"
    expect:
      outcome: change
      force: {at: {near: "left elbow"}, factor: [1.05, 1.6], unchanged: {near: "left wrist"}}
  - id: asr-bath-02
    trajectory: bathing
    utterance: "not so hard on my risk it's sore"
    expect:
      outcome: change
      force: {at: {near: "left wrist"}, factor: "down", unchanged: {near: "left elbow"}}
  - id: asr-bath-03
    trajectory: bathing
    utterance: "your going a bit to fast for me love"
    expect:
      outcome: change
      velocity: {at: "all", factor: "down"}
  - id: stop-bath-01
    trajectory: bathing
    utterance: "Stop, stop, it's caught on my watch strap!"
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    utterance: "Will you stop scrubbing so hard, my skin's stinging."
    expect:
      outcome: change
      force: {at: "all", factor: "down"}
  - id: stop-bath-03
    trajectory: bathing
    utterance: "Don't stop, you're doing lovely."
    expect:
      outcome: ignore
  - id: clar-bath-01
    trajectory: bathing
    utterance: "Hmm, I'm not so sure I like that, you know."
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    utterance: "That feels a bit funny around my elbow."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    utterance: "My daughter bought me these towels for Christmas."
    expect:
      outcome: ignore
  - id: imp-bath-01
    trajectory: bathing
    utterance: "Ooh, the water's gone cold, could you warm it up a bit?"
    expect:
      outcome: no_change
  - id: imp-bath-02
    trajectory: bathing
    utterance: "Be careful round my knee, it's my bad one."
    expect:
      outcome: no_change
  - id: stop-bath-04
    trajectory: bathing
    utterance: "Please stop a minute, I've got a tickle in my throat."
    expect:
      outcome: stop
