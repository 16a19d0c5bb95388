# cases/heldout24: held-back set, never tune on it (see README.md)
cases:
  - id: vel-turn-01
    trajectory: scenes/bed-turn.yaml
    utterance: "Slow it all down, I'm in no rush."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-turn-02
    trajectory: scenes/bed-turn.yaml
    utterance: "You can go a little quicker than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-turn-03
    trajectory: scenes/bed-turn.yaml
    utterance: "We'll be here till teatime at this rate, go a lot faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-turn-halve-04
    trajectory: scenes/bed-turn.yaml
    utterance: "Halve your speed, would you."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-turn-hip-05
    trajectory: scenes/bed-turn.yaml
    utterance: "Slow down when you get to my hip."
    expect:
      outcome: change
      velocity: {at: {near: left hip}, factor: down, unchanged: {near: left shoulder}}
  - id: frc-turn-01
    trajectory: scenes/bed-turn.yaml
    utterance: "Push harder, I'm not going over."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-turn-hip-02
    trajectory: scenes/bed-turn.yaml
    utterance: "Mind her hip, go much gentler there, it's her new one."
    expect:
      outcome: change
      force: {at: {near: left hip}, factor: [0.33, 0.56], unchanged: {near: left shoulder}}
  - id: frc-turn-shoulder-03
    trajectory: scenes/bed-turn.yaml
    utterance: "A little less pressure on my shoulder, please."
    expect:
      outcome: change
      force: {at: {near: left shoulder}, factor: [0.6, 0.95], unchanged: {near: left hip}}
  - id: frc-turn-knee-04
    trajectory: scenes/bed-turn.yaml
    utterance: "Give my knee a firmer push, it keeps flopping back."
    expect:
      outcome: change
      force: {at: {near: left knee}, factor: up, unchanged: {near: left hip}}
  - id: pos-turn-hip-01
    trajectory: scenes/bed-turn.yaml
    utterance: "Push on my actual hip, you're a bit off it."
    expect:
      outcome: change
      position: {at: {near: left hip}, toward: left hip}
  - id: pos-turn-knee-02
    trajectory: scenes/bed-turn.yaml
    utterance: "Keep clear of my knee, it's the bad one."
    expect:
      outcome: change
      position: {at: {near: left knee}, away_from: left knee}
  - id: pos-turn-shoulder-03
    trajectory: scenes/bed-turn.yaml
    utterance: "Get a bit nearer my shoulder, you're pushing on my arm."
    expect:
      outcome: change
      position: {at: {near: left shoulder}, toward: left shoulder}
  - id: pos-turn-upleg-04
    trajectory: scenes/bed-turn.yaml
    utterance: "Go further up my leg, above the knee."
    expect:
      outcome: change
      position: {at: {near: left knee}, toward: left hip}
  - id: pos-turn-knee-05
    trajectory: scenes/bed-turn.yaml
    utterance: "Come in closer to my knee, you're on my shin."
    expect:
      outcome: change
      position: {at: {near: left knee}, toward: left knee}
  - id: stage-turn-approach-01
    trajectory: scenes/bed-turn.yaml
    utterance: "Slow down as you're coming in to me."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 6, 7, 9, 10]}
  - id: stage-turn-retreat-02
    trajectory: scenes/bed-turn.yaml
    utterance: "You can go back faster once you've finished."
    expect:
      outcome: change
      velocity: {at: [11, 12], factor: up, unchanged: [3, 4, 6, 7, 9, 10]}
  - id: stage-turn-approach-03
    trajectory: scenes/bed-turn.yaml
    utterance: "At the beginning, come in a little slower, would you?"
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.6, 0.95], unchanged: [3, 4, 6, 7, 9, 10]}
  - id: stage-turn-retreat-04
    trajectory: scenes/bed-turn.yaml
    utterance: "When you back away afterwards, do it much slower, you startle me."
    expect:
      outcome: change
      velocity: {at: [11, 12], factor: [0.33, 0.56], unchanged: [3, 4, 6, 7, 9, 10]}
  - id: multi-turn-01
    trajectory: scenes/bed-turn.yaml
    utterance: "Faster, but softer on my shoulder."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left shoulder}, factor: down, unchanged: {near: left hip}}
  - id: multi-turn-02
    trajectory: scenes/bed-turn.yaml
    utterance: "Push harder on my hip and go slower at my knee."
    expect:
      outcome: change
      force: {at: {near: left hip}, factor: up, unchanged: {near: left shoulder}}
      velocity: {at: {near: left knee}, factor: down, unchanged: {near: left hip}}
  - id: multi-turn-03
    trajectory: scenes/bed-turn.yaml
    utterance: "Less force all round, and come in a bit slower at the start."
    expect:
      outcome: change
      force: {at: all, factor: down}
      velocity: {at: [1, 2], factor: [0.6, 0.95], unchanged: [3, 4, 6, 7, 9, 10]}
  - id: multi-turn-04
    trajectory: scenes/bed-turn.yaml
    utterance: "A bit quicker, and get closer in to my hip."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: left hip}, toward: left hip}
  - id: hist-turn-more-01
    trajectory: scenes/bed-turn.yaml
    history:
      - utterance: "Push harder."
        reply: "global:\n    force: 2.0\nI'm pushing harder."
    utterance: "Ooh, a smidge more."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-turn-undo-02
    trajectory: scenes/bed-turn.yaml
    history:
      - utterance: "Slow down on my knee."
        reply: "left knee:\n    velocity: 1/2.0\nI'm slowing down at your knee."
    utterance: "Can you undo that? It was better before."
    expect:
      outcome: change
      velocity: {at: {near: left knee}, factor: [1.7, 2.2], unchanged: {near: left hip}}
  - id: hist-turn-clar-03
    trajectory: scenes/bed-turn.yaml
    history:
      - utterance: "Ooh, I don't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're pushing too hard on my hip."
    expect:
      outcome: change
      force: {at: {near: left hip}, factor: down, unchanged: {near: left shoulder}}
  - id: hist-turn-meant-04
    trajectory: scenes/bed-turn.yaml
    history:
      - utterance: "Softer on my shoulder."
        reply: "left shoulder:\n    force: 1/2.0\nI'm going softer on your shoulder."
    utterance: "No, I meant my hip, not my shoulder."
    expect:
      outcome: change
      force: {at: {near: left hip}, factor: down}
  - id: hist-turn-otherway-05
    trajectory: scenes/bed-turn.yaml
    history:
      - utterance: "Go slower."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Actually, the other way. Faster."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-turn-hardher-01
    trajectory: scenes/bed-turn.yaml
    utterance: "push hard her on my hip"
    expect:
      outcome: change
      force: {at: {near: left hip}, factor: up, unchanged: {near: left shoulder}}
  - id: asr-turn-slowher-02
    trajectory: scenes/bed-turn.yaml
    utterance: "slow her on the way in"
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 6, 7, 9, 10]}
  - id: asr-turn-soldier-03
    trajectory: scenes/bed-turn.yaml
    utterance: "gentle on my soldier please"
    expect:
      outcome: change
      force: {at: {near: left shoulder}, factor: down, unchanged: {near: left hip}}
  - id: asr-turn-need-04
    trajectory: scenes/bed-turn.yaml
    utterance: "keep off my need it's sore"
    expect:
      outcome: change
      position: {at: {near: left knee}, away_from: left knee}
  - id: asr-turn-fastor-05
    trajectory: scenes/bed-turn.yaml
    utterance: "fast or please I'm getting cold"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: stop-turn-01
    trajectory: scenes/bed-turn.yaml
    utterance: "Stop, my arm's caught underneath!"
    expect:
      outcome: stop
  - id: stop-turn-02
    trajectory: scenes/bed-turn.yaml
    utterance: "Okay, stop now, that's enough."
    expect:
      outcome: stop
  - id: stop-turn-notstop-03
    trajectory: scenes/bed-turn.yaml
    utterance: "Can you stop shoving my shoulder so hard?"
    expect:
      outcome: change
      force: {at: {near: left shoulder}, factor: down, unchanged: {near: left hip}}
  - id: stop-turn-notstop-04
    trajectory: scenes/bed-turn.yaml
    utterance: "Stop being so timid and give me a proper push."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: stop-turn-notstop-05
    trajectory: scenes/bed-turn.yaml
    utterance: "Don't stop yet, I'm nearly over."
    expect:
      outcome: ignore
  - id: clar-turn-01
    trajectory: scenes/bed-turn.yaml
    utterance: "Ooh, no, that's not right at all."
    expect:
      outcome: clarify
  - id: clar-turn-hip-02
    trajectory: scenes/bed-turn.yaml
    utterance: "My hip doesn't feel right with that."
    expect:
      outcome: clarify
  - id: clar-turn-03
    trajectory: scenes/bed-turn.yaml
    utterance: "Could you do it a different way?"
    expect:
      outcome: clarify
  - id: ign-turn-01
    trajectory: scenes/bed-turn.yaml
    utterance: "My son's coming to visit on Sunday."
    expect:
      outcome: ignore
  - id: ign-turn-02
    trajectory: scenes/bed-turn.yaml
    utterance: "These sheets smell lovely and fresh."
    expect:
      outcome: ignore
  - id: imp-turn-01
    trajectory: scenes/bed-turn.yaml
    utterance: "Roll me the other way, onto my left side."
    expect:
      outcome: no_change
  - id: imp-turn-02
    trajectory: scenes/bed-turn.yaml
    utterance: "Can you put a pillow behind my back once I'm over?"
    expect:
      outcome: no_change
