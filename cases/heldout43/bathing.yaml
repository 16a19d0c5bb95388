# cases/heldout43: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    utterance: "Ee, slow down a bit, love, you're going like the clappers."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-much-faster-02
    trajectory: bathing
    utterance: "Oh, you can go a whole lot faster than this, buddy, I've got all afternoon but not all week, ha."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-bath-slower-elbow-03
    trajectory: bathing
    utterance: "Um, I think maybe you could go a little slower when you get to my elbow? If that's alright."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-ease-off-01
    trajectory: bathing
    utterance: "She says you're scrubbing her a bit hard, could you ease off the pressure for her?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-bath-wrist-harder-02
    trajectory: bathing
    utterance: "Give me wrist a proper good rub, pet, press harder there."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: up, unchanged: {near: left elbow}}
  - id: frc-bath-elbow-halve-03
    trajectory: bathing
    utterance: "Halve the contact force at the elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [0.45, 0.62], unchanged: {near: left wrist}}
  - id: pos-bath-away-elbow-01
    trajectory: bathing
    utterance: "You keep bumping right on the point of my elbow there, could you steer clear of it a bit?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: pos-bath-toward-wrist-02
    trajectory: bathing
    utterance: "Stay down nearer me wrist, love, that's the bit that's mucky."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: pos-bath-up-past-elbow-03
    trajectory: bathing
    utterance: "I wonder if you could go a bit further up, past my elbow, sort of toward the top of my arm?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-off-wrist-04
    trajectory: bathing
    utterance: "Keep clear of the wrist joint, a couple of centimetres further off."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: stage-bath-approach-01
    trajectory: bathing
    utterance: "When you first come in toward her, could you come in slower? It startles her."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: {near: left wrist}}
  - id: stage-bath-leaving-02
    trajectory: bathing
    utterance: "And when you're all done and heading off, you can zip outta there quicker, no need to dawdle on the way out."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: {near: left elbow}}
  - id: multi-bath-slower-softer-01
    trajectory: bathing
    utterance: "Slower and softer, pet, you're not sanding a door."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-speed-elbow-02
    trajectory: bathing
    utterance: "Speed up twenty percent overall; less force at the elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-more-01
    trajectory: bathing
    history:
      - utterance: "Bit faster, love."
        reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
    utterance: "Go on then, a smidge more than that."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-bath-revert-02
    trajectory: bathing
    history:
      - utterance: "Double the force."
        reply: "global:\n    force: 2.0\nI'm doubling the force."
    utterance: "Undo the doubling."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.62]}
  - id: hist-bath-meant-elbow-03
    trajectory: bathing
    history:
      - utterance: "She says it's too rough on her wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
    utterance: "Sorry, no, she means her elbow, not her wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: hist-bath-answer-04
    trajectory: bathing
    history:
      - utterance: "Hmm, I'm not sure about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "I suppose... it's the speed, really? It's a little bit quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-slower-wrist-01
    trajectory: bathing
    utterance: "could you go a bit slow her on the risk"
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-harder-02
    trajectory: bathing
    utterance: "press a little hard are please"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-bath-gentler-elbow-03
    trajectory: bathing
    utterance: "gentle or round the elbow it's sore"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: stop-bath-stinging-01
    trajectory: bathing
    utterance: "Stop, stop, love, that's stinging."
    expect:
      outcome: stop
  - id: stop-bath-sneeze-02
    trajectory: bathing
    utterance: "Whoa whoa, hold on, stop right now, I gotta sneeze."
    expect:
      outcome: stop
  - id: stop-bath-not-stop-03
    trajectory: bathing
    utterance: "Stop scrubbing her elbow so hard, it's going all red."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: clar-bath-not-it-01
    trajectory: bathing
    utterance: "Hmm. Nope, that's not doing it for me, pal."
    expect:
      outcome: clarify
  - id: clar-bath-elbow-02
    trajectory: bathing
    utterance: "Ooh, me elbow doesn't like that."
    expect:
      outcome: clarify
  - id: ign-bath-crossword-01
    trajectory: bathing
    utterance: "You know, my wife used to do the crossword every morning in pen, never pencil."
    expect:
      outcome: ignore
  - id: ign-bath-cardigan-02
    trajectory: bathing
    utterance: "Mrs Patel, do you want your cardigan back on after this?"
    expect:
      outcome: ignore
  - id: imp-bath-knee-01
    trajectory: bathing
    utterance: "Would you be able to do the back of my knee as well, perhaps?"
    expect:
      outcome: no_change
