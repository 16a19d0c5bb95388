# cases/heldout29: held-back set, never tune on it (see README.md)
cases:
  - id: vel-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "Slow it right down, she's getting herself in a state."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "You could go a little quicker than this, you know."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "Take it nice and slow over my ankle, it swells up something awful."
    expect:
      outcome: change
      velocity: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
  - id: vel-stock-04
    trajectory: scenes/compression-stocking.yaml
    utterance: "Double the speed, would you? I've got a taxi coming at ten."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-stock-05
    trajectory: scenes/compression-stocking.yaml
    utterance: "It gets a bit sluggish up by the knee, can you pick up the pace there?"
    expect:
      outcome: change
      velocity: {at: {near: right knee}, factor: up, unchanged: {near: right ankle}}
  - id: frc-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "You'll need to tug a lot harder, these things are really tight."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "Go easier on her ankle bone, she bruises ever so easily."
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
  - id: frc-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "Not so heavy-handed up by my knee, that's my new knee."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: down, unchanged: {near: right ankle}}
  - id: frc-stock-04
    trajectory: scenes/compression-stocking.yaml
    utterance: "Could you use around thirty percent less force?"
    expect:
      outcome: change
      force: {at: all, factor: [0.67, 0.73]}
  - id: frc-stock-05
    trajectory: scenes/compression-stocking.yaml
    utterance: "Press a touch firmer along my shin so it goes on smooth."
    expect:
      outcome: change
      force: {at: {near: right shin}, factor: up, unchanged: {near: right foot}}
  - id: pos-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "Keep away from my knee if you can, it's very sore today."
    expect:
      outcome: change
      position: {at: {near: right knee}, away_from: right knee}
  - id: pos-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "Can you get in a little closer around my ankle? It's kinda loose there."
    expect:
      outcome: change
      position: {at: {near: right ankle}, toward: right ankle}
  - id: pos-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "You need to work it further up my leg, it's all bunched up."
    expect:
      outcome: change
      position: {at: {near: right ankle}, toward: right shin}
  - id: pos-stock-04
    trajectory: scenes/compression-stocking.yaml
    utterance: "Come down my leg a bit, you're working too high up."
    expect:
      outcome: change
      position: {at: {near: right shin}, toward: right ankle}
  - id: pos-stock-05
    trajectory: scenes/compression-stocking.yaml
    utterance: "Not so close to my foot, you keep catching my toes."
    expect:
      outcome: change
      position: {at: {near: right foot}, away_from: right foot}
  - id: pos-stock-06
    trajectory: scenes/compression-stocking.yaml
    utterance: "Take it right up close under my knee at the end, there's a gap."
    expect:
      outcome: change
      position: {at: {near: right knee}, toward: right knee}
  - id: stage-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "Go slower when you're moving away from me afterwards."
    expect:
      outcome: change
      velocity: {at: [11, 12, 13], factor: down, unchanged: [3, 4, 5, 8, 9, 10]}
  - id: stage-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "You can come at me a bit faster to begin with, that part's fine."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [1.05, 1.6], unchanged: [3, 4, 5, 8, 9, 10]}
  - id: stage-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "Coming in towards my foot you're too fast, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 8, 9, 10]}
  - id: multi-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "Slower over the ankle and a bit harder on the shin."
    expect:
      outcome: change
      velocity: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
      force: {at: {near: right shin}, factor: up, unchanged: {near: right foot}}
  - id: multi-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "Gentler and quicker, please, if that's possible."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: multi-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "Ease off a lot and keep right away from my knee."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
      position: {at: {near: right knee}, away_from: right knee}
  - id: hist-stock-01
    trajectory: scenes/compression-stocking.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Actually that's too quick now, put it back how it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: hist-stock-02
    trajectory: scenes/compression-stocking.yaml
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Yes, and a little more again."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-stock-03
    trajectory: scenes/compression-stocking.yaml
    history:
      - utterance: "Slow down by my ankle."
        reply: "right ankle:\n    velocity: 1/2.0\nI'm slowing down at your ankle."
    utterance: "Same again at the knee, please."
    expect:
      outcome: change
      velocity: {at: {near: right knee}, factor: down, unchanged: {near: right ankle}}
  - id: hist-stock-04
    trajectory: scenes/compression-stocking.yaml
    history:
      - utterance: "That doesn't feel right on my foot."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your foot?"
    utterance: "You're pressing too hard."
    expect:
      outcome: change
      force: {at: {near: right foot}, factor: down}
  - id: hist-stock-05
    trajectory: scenes/compression-stocking.yaml
    history:
      - utterance: "Keep away from my knee."
        reply: "right knee:\n    attract: 1/2.0\nI'll keep away from your knee."
    utterance: "Even further than that."
    expect:
      outcome: change
      position: {at: {closest: right knee, count: 1}, away_from: right knee}
  - id: asr-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "slow down over my uncle"
    expect:
      outcome: change
      velocity: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
  - id: asr-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "less pressure on my need please"
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: down, unchanged: {near: right ankle}}
  - id: asr-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "can you go a bit fast or than that"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-stock-04
    trajectory: scenes/compression-stocking.yaml
    utterance: "a bit gentler on the chin were it goes over"
    expect:
      outcome: change
      force: {at: {near: right shin}, factor: down, unchanged: {near: right foot}}
  - id: asr-stock-05
    trajectory: scenes/compression-stocking.yaml
    utterance: "not so close to my toast"
    expect:
      outcome: change
      position: {at: {near: right foot}, away_from: right foot}
  - id: stop-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "Stop, stop, it's caught on my toenail!"
    expect:
      outcome: stop
  - id: stop-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "Can you stop, please? I need to sit back."
    expect:
      outcome: stop
  - id: stop-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "Stop right now, I've got cramp in my calf."
    expect:
      outcome: stop
  - id: stop-stock-04
    trajectory: scenes/compression-stocking.yaml
    utterance: "Can you stop yanking on it so hard?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: clar-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "Ugh, that's not nice at all."
    expect:
      outcome: clarify
  - id: clar-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "Something's not right at my ankle."
    expect:
      outcome: clarify
  - id: clar-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "I don't much like how that's going."
    expect:
      outcome: clarify
  - id: ign-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "These are the ones the district nurse brought round on Tuesday."
    expect:
      outcome: ignore
  - id: ign-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "My legs always swell up in this heat."
    expect:
      outcome: ignore
  - id: ign-stock-03
    trajectory: scenes/compression-stocking.yaml
    utterance: "Do you think it'll rain later?"
    expect:
      outcome: no_change
  - id: imp-stock-01
    trajectory: scenes/compression-stocking.yaml
    utterance: "Could you pop my slippers on for me after?"
    expect:
      outcome: no_change
  - id: imp-stock-02
    trajectory: scenes/compression-stocking.yaml
    utterance: "Pull it right up over my hip while you're at it."
    expect:
      outcome: no_change
