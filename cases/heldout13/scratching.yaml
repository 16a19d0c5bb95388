# cases/heldout13: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-01
    trajectory: scratching
    utterance: "Scratch a bit faster, would you?"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.05, 1.6]}
  - id: vel-scr-02
    trajectory: scratching
    utterance: "Whoa, slow down, you're going like the clappers."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: vel-scr-03
    trajectory: scratching
    utterance: "Can you go twice as fast?"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.9, 2.1]}
  - id: frc-scr-01
    trajectory: scratching
    utterance: "Dig in a bit deeper, it's itching like mad."
    expect:
      outcome: change
      force: {"at": "all", "factor": [1.05, 1.6]}
  - id: frc-scr-02
    trajectory: scratching
    utterance: "Much too hard, you'll break the skin."
    expect:
      outcome: change
      force: {"at": "all", "factor": [0.33, 0.56]}
  - id: pos-scr-01
    trajectory: scratching
    utterance: "A bit higher up, nearer my elbow, that's where the itch is."
    expect:
      outcome: change
      position: {"at": {"near": "left wrist"}, "toward": "left elbow"}
  - id: pos-scr-02
    trajectory: scratching
    utterance: "Move off my wrist a bit, it's sore right on the joint."
    expect:
      outcome: change
      position: {"at": {"near": "left wrist"}, "away_from": "left wrist"}
  - id: stage-scr-01
    trajectory: scratching
    utterance: "No need to hang about when you're pulling away afterwards."
    expect:
      outcome: change
      velocity: {"at": [13, 14], "factor": "up", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-02
    trajectory: scratching
    utterance: "Come in nice and slow at the beginning so I can see you coming."
    expect:
      outcome: change
      velocity: {"at": [1, 2], "factor": "down", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-01
    trajectory: scratching
    utterance: "Quicker strokes but not so heavy-handed."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
      force: {"at": "all", "factor": "down"}
  - id: multi-scr-02
    trajectory: scratching
    utterance: "A touch harder and a little further up toward the elbow."
    expect:
      outcome: change
      force: {"at": "all", "factor": [1.05, 1.6]}
      position: {"at": {"near": "left wrist"}, "toward": "left elbow"}
  - id: hist-scr-01
    trajectory: scratching
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Ooh, too much now, back off a little."
    expect:
      outcome: change
      force: {"at": "all", "factor": [0.5, 0.95]}
  - id: hist-scr-02
    trajectory: scratching
    history:
      - utterance: "Go further up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving further up your arm."
    utterance: "Even further."
    expect:
      outcome: change
      position: {"at": {"near": "left wrist"}, "toward": "left elbow"}
  - id: hist-scr-03
    trajectory: scratching
    history:
      - utterance: "Slow down a lot."
        reply: "global:\n    velocity: 1/3.0\nI'm slowing down a lot."
    utterance: "Go back to how fast you were before."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [2.7, 3.3]}
  - id: asr-scr-01
    trajectory: scratching
    utterance: "scratch a little hard her please"
    expect:
      outcome: change
      force: {"at": "all", "factor": [1.05, 1.6]}
  - id: asr-scr-02
    trajectory: scratching
    utterance: "slow down near my rest"
    expect:
      outcome: change
      velocity: {"at": {"near": "left wrist"}, "factor": "down"}
  - id: stop-scr-01
    trajectory: scratching
    utterance: "Stop, that's enough now, thank you."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    utterance: "Stop stop stop, that's plenty!"
    expect:
      outcome: stop
  - id: stop-scr-03
    trajectory: scratching
    utterance: "Please stop scratching now, the itch has gone."
    expect:
      outcome: stop
  - id: stop-scr-04
    trajectory: scratching
    utterance: "Stop going so slowly, it's driving me mad."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
  - id: clar-scr-01
    trajectory: scratching
    utterance: "That's not doing it for me."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    utterance: "Ugh, no, that's wrong."
    expect:
      outcome: clarify
  - id: clar-scr-03
    trajectory: scratching
    utterance: "It feels strange on my wrist."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    utterance: "These midges were terrible in the garden yesterday."
    expect:
      outcome: ignore
  - id: imp-scr-01
    trajectory: scratching
    utterance: "Could you have a go at the itch on my back instead?"
    expect:
      outcome: no_change
