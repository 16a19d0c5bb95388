# cases/heldout21: held-back set, never tune on it (see README.md)

cases:
  - id: vel-scr-faster-01
    trajectory: scratching
    utterance: "Can you speed it up some? This itch is driving me nuts."
    expect:
      outcome: change
      velocity: {at: "all", factor: "up"}
  - id: vel-scr-half-02
    trajectory: scratching
    utterance: "Can we run it at half the speed?"
    expect:
      outcome: change
      velocity: {at: "all", factor: [0.45, 0.55]}
  - id: frc-scr-harder-01
    trajectory: scratching
    utterance: "Really dig in, I can barely feel it."
    expect:
      outcome: change
      force: {at: "all", factor: "up"}
  - id: frc-scr-wee-02
    trajectory: scratching
    utterance: "A wee bit harder, if you don't mind."
    expect:
      outcome: change
      force: {at: "all", factor: [1.05, 1.6]}
  - id: frc-scr-softer-03
    trajectory: scratching
    utterance: "Ouch, quit being so rough, my skin's real thin."
    expect:
      outcome: change
      force: {at: "all", factor: "down"}
  - id: pos-scr-up-01
    trajectory: scratching
    utterance: "The itch is further up, closer to my elbow."
    expect:
      outcome: change
      position: {at: {near: "left wrist"}, toward: "left elbow"}
  - id: pos-scr-away-02
    trajectory: scratching
    utterance: "You're right on my wrist bone, move off it a little."
    expect:
      outcome: change
      position: {at: {near: "left wrist"}, away_from: "left wrist"}
  - id: pos-scr-middle-03
    trajectory: scratching
    utterance: "Ooh, more towards the middle of my forearm."
    expect:
      outcome: change
      position: {at: {near: "left wrist"}, toward: "left elbow"}
  - id: stage-scr-in-01
    trajectory: scratching
    utterance: "Take it slower as you're coming in to my arm."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: "down", unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-out-02
    trajectory: scratching
    utterance: "When you're finished, pull away a bit faster."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: [1.05, 1.6], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-01
    trajectory: scratching
    utterance: "Harder and quicker, it's really itchy!"
    expect:
      outcome: change
      velocity: {at: "all", factor: "up"}
      force: {at: "all", factor: "up"}
  - id: multi-scr-02
    trajectory: scratching
    utterance: "Go up toward my elbow and a little slower, please."
    expect:
      outcome: change
      velocity: {at: "all", factor: [0.6, 0.95]}
      position: {at: {near: "left wrist"}, toward: "left elbow"}
  - id: multi-scr-03
    trajectory: scratching
    utterance: "Gentler, and not right on the wrist bone."
    expect:
      outcome: change
      force: {at: "all", factor: "down"}
      position: {at: {near: "left wrist"}, away_from: "left wrist"}
  - id: hist-scr-more-01
    trajectory: scratching
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Just a smidge more than that, if you would."
    expect:
      outcome: change
      force: {at: "all", factor: [1.05, 1.6]}
  - id: hist-scr-undo-02
    trajectory: scratching
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Actually, undo that, it was better before."
    expect:
      outcome: change
      velocity: {at: "all", factor: [1.8, 2.2]}
  - id: hist-scr-clar-03
    trajectory: scratching
    history:
      - utterance: "Hmm, that's not quite the spot."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Further up, nearer my elbow."
    expect:
      outcome: change
      position: {at: {near: "left wrist"}, toward: "left elbow"}
  - id: hist-scr-back-04
    trajectory: scratching
    history:
      - utterance: "Higher up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving up toward your elbow."
    utterance: "Oops, too far, come back down a bit."
    expect:
      outcome: change
      position: {at: [4, 6, 8, 10, 12], toward: "left wrist"}
  - id: hist-scr-meant-05
    trajectory: scratching
    history:
      - utterance: "Faster, please."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "No, no, I said harder, not faster."
    expect:
      outcome: change
      force: {at: "all", factor: "up"}
      velocity: {at: "all", factor: [0.4, 0.6]}
  - id: asr-scr-01
    trajectory: scratching
    utterance: "scratch a bit hard or please"
    expect:
      outcome: change
      force: {at: "all", factor: [1.05, 1.6]}
  - id: asr-scr-02
    trajectory: scratching
    utterance: "a bit hire up my arm please"
    expect:
      outcome: change
      position: {at: {near: "left wrist"}, toward: "left elbow"}
  - id: asr-scr-03
    trajectory: scratching
    utterance: "softer on the rest please it's sensitive"
    expect:
      outcome: change
      force: {at: {near: "left wrist"}, factor: "down"}
  - id: stop-scr-01
    trajectory: scratching
    utterance: "Stop! That's plenty now, thank you."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    utterance: "Stop scratching the same spot over and over, move up a bit."
    expect:
      outcome: change
      position: {at: {near: "left wrist"}, toward: "left elbow"}
  - id: stop-scr-03
    trajectory: scratching
    utterance: "Okay, you can stop now, the itch has gone."
    expect:
      outcome: stop
  - id: clar-scr-01
    trajectory: scratching
    utterance: "Ugh, no, that's not it."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    utterance: "Something's off around my wrist."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    utterance: "The mosquitoes were dreadful in the garden last night."
    expect:
      outcome: ignore
  - id: imp-scr-01
    trajectory: scratching
    utterance: "Can you do my back after this? It's itching like mad."
    expect:
      outcome: no_change
  - id: imp-scr-02
    trajectory: scratching
    utterance: "Scratch my right ankle next."
    expect:
      outcome: no_change
