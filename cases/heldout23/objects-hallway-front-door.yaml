# cases/heldout23: held-back set, never tune on it (see README.md)
cases:
  - id: obj-dor-vel-faster-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "You're taking forever with this door, get a move on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-dor-vel-slightly-slower-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Just a fraction slower on this door, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-dor-vel-double-03
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Could you go at double the speed? We've got people coming round at four."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: obj-dor-vel-handle-04
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Take your time around the door handle, it's gone a bit loose."
    expect:
      outcome: change
      velocity: {at: {near: door handle}, factor: down, unchanged: {near: letterbox}}
  - id: obj-dor-frc-waytoohard-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Steady on, you're scrubbing way too hard, it's only a painted door."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-dor-frc-elbowgrease-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Put a touch more elbow grease into the panels, would you."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-dor-frc-spyhole-03
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Press harder round the spy hole, there are sticky fingerprints all over it."
    expect:
      outcome: change
      force: {at: {near: spy hole}, factor: up, unchanged: {near: letterbox}}
  - id: obj-dor-pos-toward-letterbox-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Get in closer round the letterbox, you keep missing the edges of it."
    expect:
      outcome: change
      position: {at: {near: letterbox}, toward: letterbox}
  - id: obj-dor-pos-toward-hook-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Can you go nearer the coat hook? That's where all the grime builds up."
    expect:
      outcome: change
      position: {at: {near: coat hook}, toward: coat hook}
  - id: obj-dor-pos-away-chain-03
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Don't go so close to the door chain, it rattles and makes me jump."
    expect:
      outcome: change
      position: {at: {near: door chain}, away_from: door chain}
  - id: obj-dor-pos-away-handle-04
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Keep well clear of the door handle, I don't want it knocked off."
    expect:
      outcome: change
      position: {at: {near: door handle}, away_from: door handle}
  - id: obj-dor-shift-left-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "A little further over to the left, there's a mark you keep missing."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-dor-shift-up-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Could you work a bit higher up the door?"
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: obj-dor-shift-right-03
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Shift over to the right by a couple of inches."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-dor-stage-approach-slower-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Take it slower while you're coming in towards the door."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10]}
  - id: obj-dor-stage-retreat-faster-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Once you've finished the door you can head back a lot quicker."
    expect:
      outcome: change
      velocity: {at: [12, 13], factor: [1.8, 3.0], unchanged: [4, 5, 6, 7, 8, 9, 10]}
  - id: obj-dor-multi-faster-gentler-handle-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Quicker overall, but go gentler round the door handle."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: door handle}, factor: down, unchanged: {near: spy hole}}
  - id: obj-dor-multi-slower-lighter-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Slow down, and ease off the pressure a little too."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-dor-multi-right-harder-03
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Nudge it a bit to the right and press a little harder while you're at it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: all, direction: right}
  - id: obj-dor-hist-more-01
    trajectory: scenes/hallway-front-door.yaml
    history:
      - utterance: "Could you go a little quicker?"
        reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
    utterance: "Bit more than that, pet, you're still dawdling."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: obj-dor-hist-undo-02
    trajectory: scenes/hallway-front-door.yaml
    history:
      - utterance: "Press harder round the letterbox, it's grubby."
        reply: "letterbox:\n    force: 2.0\nI'll press harder around the letterbox."
    utterance: "Actually, can you put that back to how you had it before?"
    expect:
      outcome: change
      force: {at: {near: letterbox}, factor: down, unchanged: {near: spy hole}}
  - id: obj-dor-hist-otherway-03
    trajectory: scenes/hallway-front-door.yaml
    history:
      - utterance: "Move over to the left a bit."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
    utterance: "No, the other way, sorry, my mistake."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-dor-hist-answer-04
    trajectory: scenes/hallway-front-door.yaml
    history:
      - utterance: "Hmm, that's not quite right around the letterbox."
        reply: "global:\n    clarification: true\nWhat would you like me to change around the letterbox?"
    utterance: "Just go slower there, the flap keeps catching."
    expect:
      outcome: change
      velocity: {at: {near: letterbox}, factor: down, unchanged: {near: spy hole}}
  - id: obj-dor-asr-faster-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "go a bit fast or would you"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-dor-asr-gentle-letterbox-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "be more jen tell around the letter box"
    expect:
      outcome: change
      force: {at: {near: letterbox}, factor: down, unchanged: {near: spy hole}}
  - id: obj-dor-asr-away-spyhole-03
    trajectory: scenes/hallway-front-door.yaml
    utterance: "keep away from the spy hall"
    expect:
      outcome: change
      position: {at: {near: spy hole}, away_from: spy hole}
  - id: obj-dor-asr-chain-04
    trajectory: scenes/hallway-front-door.yaml
    utterance: "less pressure round the door Jane please"
    expect:
      outcome: change
      force: {at: {near: door chain}, factor: down, unchanged: {near: letterbox}}
  - id: obj-dor-stop-knock-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Stop! Someone's knocking."
    expect:
      outcome: stop
  - id: obj-dor-stop-please-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Please stop now, I need to get to the door."
    expect:
      outcome: stop
  - id: obj-dor-stop-not-pressing-03
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Stop pressing so hard on the door, the paint's still new."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-dor-stop-not-rushing-04
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Can you stop rushing around the door handle?"
    expect:
      outcome: change
      velocity: {at: {near: door handle}, factor: down, unchanged: {near: letterbox}}
  - id: obj-dor-clar-general-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Hmm, that's not what I had in mind at all."
    expect:
      outcome: clarify
  - id: obj-dor-clar-spyhole-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Something's not right around the spy hole."
    expect:
      outcome: clarify
  - id: obj-dor-ign-postman-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "The postman's ever so late today."
    expect:
      outcome: ignore
  - id: obj-dor-imp-hinges-01
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Could you give the hinges a squirt of oil while you're there?"
    expect:
      outcome: no_change
  - id: obj-dor-imp-doorbell-02
    trajectory: scenes/hallway-front-door.yaml
    utterance: "Go slower near the doorbell."
    expect:
      outcome: no_change
