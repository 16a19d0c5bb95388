# cases/heldout46: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    utterance: "Ee, you're going at it like a steam train, love, slow down a bit."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: vel-bath-faster-02
    trajectory: bathing
    utterance: "Bump the speed up fifty percent across the board."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.4, 1.6]}
  - id: vel-bath-elbow-03
    trajectory: bathing
    utterance: "Um, I think maybe you could go a little slower around my elbow? If that's alright."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: [0.5, 0.97], unchanged: {near: left wrist}}
  - id: frc-bath-gentler-01
    trajectory: bathing
    utterance: "Well, I'll tell you, that cloth's scrubbing me like a dirty pot. Could you lighten up on the pressure some?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-bath-wrist-02
    trajectory: bathing
    utterance: "She bruises ever so easily round her wrist, so could you not press as hard there?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-double-03
    trajectory: bathing
    utterance: "Contact force: times two, please."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}
  - id: pos-bath-away-elbow-01
    trajectory: bathing
    utterance: "Keep off me elbow if you can, love, it's been giving me gyp all week."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: pos-bath-toward-elbow-02
    trajectory: bathing
    utterance: "You're kinda quitting short of the elbow there, bud, get right on in to it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-up-shoulder-03
    trajectory: bathing
    utterance: "Would it be possible to go, um, a bit further up my arm? Towards the shoulder, I mean, sort of."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-down-wrist-04
    trajectory: bathing
    utterance: "Lower down the arm. Wrist end."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}
  - id: stage-bath-approach-01
    trajectory: bathing
    utterance: "He gets nervous when it comes at him, so go slower on the way in, please."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-retreat-02
    trajectory: bathing
    utterance: "Once you're done with the washing and heading back, you can speed it up, no need to dawdle."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-01
    trajectory: bathing
    utterance: "Slower overall, and less force at the elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-02
    trajectory: bathing
    utterance: "Sorry, could you maybe be a bit gentler, and, um, also a little quicker? If that makes sense."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: all, factor: [0.5, 0.95]}
  - id: hist-bath-more-01
    trajectory: bathing
    history:
      - utterance: "Go a bit slower, love."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Slower than that, I can't keep up wi' you."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-bath-undo-02
    trajectory: bathing
    history:
      - utterance: "Press harder on her elbow."
        reply: "left elbow:\n    force: 2.0\nI'm pressing harder at her elbow."
    utterance: "Oh, she didn't like that, can you put it back to how it was?"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-answer-03
    trajectory: bathing
    history:
      - utterance: "Whoa, hey, that's weird."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Ah, it's just the wrist, you're rubbing it too darn hard."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: hist-bath-meant-04
    trajectory: bathing
    history:
      - utterance: "Could you slow down near my wrist?"
        reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down near your wrist."
    utterance: "Oh sorry, no, I think I actually meant the elbow, not the wrist."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down}
  - id: asr-bath-01
    trajectory: bathing
    utterance: "go slow her on my risk please"
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-02
    trajectory: bathing
    utterance: "let's pressure on my elbow please it's sore"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: asr-bath-03
    trajectory: bathing
    utterance: "could you go a bit fast or if you can"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: stop-bath-01
    trajectory: bathing
    utterance: "Ee, stop, love, stop, I've had me fill of washing for today."
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    utterance: "Hey, hold on, stop a sec, my arm's cramping up."
    expect:
      outcome: stop
  - id: stop-bath-notstop-03
    trajectory: bathing
    utterance: "Can you stop rubbing so hard on her wrist, it's going all red."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: clar-bath-01
    trajectory: bathing
    utterance: "Hmm, I'm not sure, it just feels a bit... off, somehow?"
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    utterance: "Ooh, that's not right at all, that."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    utterance: "There you go, Dad, nearly done, then we'll get your cardigan on."
    expect:
      outcome: ignore
  - id: ign-bath-02
    trajectory: bathing
    utterance: "You know, my late wife used to do this for me, God rest her."
    expect:
      outcome: ignore
  - id: imp-bath-01
    trajectory: bathing
    utterance: "Add a pass on the left knee afterwards."
    expect:
      outcome: no_change
