# cases/heldout11: held-back set, never tune on it (see README.md)
# writer B, scene: massage of the left foot up to the shin (scenes/foot-rub.yaml)
cases:
  - id: vel-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "Slower, please, I'm enjoying this."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Ever so slightly quicker, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-foot-03
    trajectory: scenes/foot-rub.yaml
    utterance: "Take it slower over my ankle, it's the arthritis."
    expect:
      outcome: change
      velocity: {at: {near: left ankle}, factor: down, unchanged: [1, 13]}
  - id: vel-foot-04
    trajectory: scenes/foot-rub.yaml
    utterance: "Can you go quicker over the toes? They're ticklish."
    expect:
      outcome: change
      velocity: {at: {near: left toes}, factor: up, unchanged: [1, 10, 11, 12, 13]}
  - id: vel-foot-05
    trajectory: scenes/foot-rub.yaml
    utterance: "Half that speed, please, love."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-foot-06
    trajectory: scenes/foot-rub.yaml
    utterance: "It's all a bit slow and plodding, isn't it."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-foot-07
    trajectory: scenes/foot-rub.yaml
    utterance: "Slow right down when you get up to my shin."
    expect:
      outcome: change
      velocity: {at: {near: left shin}, factor: down, unchanged: [1, 2, 3, 7, 13]}
  - id: frc-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "Firmer, please, really work it in."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Owww, my bunion! Not so hard on my toes."
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down, unchanged: [10, 11]}
  - id: frc-foot-03
    trajectory: scenes/foot-rub.yaml
    utterance: "You can dig in a lot harder on the shin."
    expect:
      outcome: change
      force: {at: {closest: left shin, count: 1}, factor: [1.7, 3.0], unchanged: [3, 7]}
  - id: frc-foot-04
    trajectory: scenes/foot-rub.yaml
    utterance: "Just a smidge lighter overall."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-foot-05
    trajectory: scenes/foot-rub.yaml
    utterance: "Press a bit harder on the top of my foot."
    expect:
      outcome: change
      force: {at: {near: left foot}, factor: [1.05, 1.6]}
  - id: frc-foot-06
    trajectory: scenes/foot-rub.yaml
    utterance: "That's too rough on my ankle bone."
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: down}
  - id: frc-foot-07
    trajectory: scenes/foot-rub.yaml
    utterance: "I can barely feel it, to be honest."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: pos-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "Go on further up past my ankle."
    expect:
      outcome: change
      position: {at: {near: left ankle}, toward: left shin}
  - id: pos-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Move a bit to the left, you're missing the outside of my foot."
    expect:
      outcome: change
      position: {at: {near: left foot}, direction: left}
  - id: pos-foot-03
    trajectory: scenes/foot-rub.yaml
    utterance: "Keep off my toes, they're sore today."
    expect:
      outcome: change
      position: {at: {near: left toes}, away_from: left toes}
  - id: pos-foot-04
    trajectory: scenes/foot-rub.yaml
    utterance: "Come in closer round the ankle."
    expect:
      outcome: change
      position: {at: {near: left ankle}, toward: left ankle}
  - id: pos-foot-05
    trajectory: scenes/foot-rub.yaml
    utterance: "Lower down, nearer my toes."
    expect:
      outcome: change
      position: {at: {near: left foot}, toward: left toes}
  - id: pos-foot-06
    trajectory: scenes/foot-rub.yaml
    utterance: "Could you go up a bit higher on my shin, closer to the knee?"
    expect:
      outcome: change
      position: {at: {near: left shin}, toward: left knee}
  - id: stage-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "Quicker on the way in, I don't need to wait for you."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 7, 8, 9, 10, 11]}
  - id: stage-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Don't rush off afterwards, go slowly when you pull away."
    expect:
      outcome: change
      velocity: {at: [12, 13], factor: down, unchanged: [3, 4, 5, 7, 8, 9, 10, 11]}
  - id: stage-foot-03
    trajectory: scenes/foot-rub.yaml
    utterance: "Come in slower at the start, you made me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 7, 8, 9, 10, 11]}
  - id: stage-foot-04
    trajectory: scenes/foot-rub.yaml
    utterance: "When you're finished you can zip back a lot faster."
    expect:
      outcome: change
      velocity: {at: [12, 13], factor: [1.8, 3.0], unchanged: [3, 4, 5, 7, 8, 9, 10, 11]}
  - id: multi-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "Slower and firmer, like a proper massage."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: up}
  - id: multi-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Gentler on my toes, and a bit faster overall."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left toes}, factor: down, unchanged: [10, 11]}
  - id: multi-foot-03
    trajectory: scenes/foot-rub.yaml
    utterance: "Get closer to the ankle and slow down there."
    expect:
      outcome: change
      velocity: {at: {near: left ankle}, factor: down, unchanged: [1, 13]}
      position: {at: {near: left ankle}, toward: left ankle}
  - id: hist-foot-01
    trajectory: scenes/foot-rub.yaml
    history:
      - utterance: "Press harder on my ankle."
        reply: "left ankle:\n    force: 2.0\nI'm pressing harder on your ankle."
    utterance: "Ooh yes, that's good, just a little bit more."
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: [1.05, 1.6]}
  - id: hist-foot-02
    trajectory: scenes/foot-rub.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Sorry, I meant slower, not faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.3, 0.5]}
  - id: hist-foot-03
    trajectory: scenes/foot-rub.yaml
    history:
      - utterance: "Something's not right with my toes."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your toes?"
    utterance: "It's too heavy, you're leaning on them."
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down, unchanged: [10, 11]}
  - id: hist-foot-04
    trajectory: scenes/foot-rub.yaml
    history:
      - utterance: "Closer to my shin."
        reply: "left shin:\n    attract: 2.0\nI'm moving closer to your shin."
    utterance: "Actually, undo that last one, please."
    expect:
      outcome: change
      position: {at: {near: left shin}, away_from: left shin}
  - id: hist-foot-05
    trajectory: scenes/foot-rub.yaml
    history:
      - utterance: "Faster over my toes."
        reply: "left toes:\n    velocity: 2.0\nI'll go faster over your toes."
    utterance: "Other way round, I meant slower over them."
    expect:
      outcome: change
      velocity: {at: {near: left toes}, factor: down, unchanged: [1, 10, 11, 12, 13]}
  - id: asr-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "not so hard on the uncle please"
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: down}
    note: "uncle: ankle"
  - id: asr-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "slow down over the toast"
    expect:
      outcome: change
      velocity: {at: {near: left toes}, factor: down, unchanged: [1, 10, 11, 12, 13]}
    note: "toast: toes"
  - id: asr-foot-03
    trajectory: scenes/foot-rub.yaml
    utterance: "bit farmer please"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
    note: "farmer: firmer"
  - id: stop-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "Stop, stop, I've got cramp!"
    expect:
      outcome: stop
  - id: stop-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Could you stop now, please? That's plenty."
    expect:
      outcome: stop
  - id: stop-foot-03
    trajectory: scenes/foot-rub.yaml
    utterance: "STOP. My foot's gone all funny."
    expect:
      outcome: stop
  - id: stop-foot-04
    trajectory: scenes/foot-rub.yaml
    utterance: "Stop digging into my toes like that."
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down, unchanged: [10, 11]}
    note: "not a stop"
  - id: stop-foot-05
    trajectory: scenes/foot-rub.yaml
    utterance: "Can you stop dawdling, I've got my programme at four."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
    note: "not a stop"
  - id: clar-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "Nah, that's not how I like it."
    expect:
      outcome: clarify
  - id: clar-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Something's a bit off with my ankle."
    expect:
      outcome: clarify
  - id: clar-foot-03
    trajectory: scenes/foot-rub.yaml
    utterance: "Oh, I don't know, it just feels strange."
    expect:
      outcome: clarify
  - id: ign-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "My feet are always freezing in the winter."
    expect:
      outcome: ignore
  - id: ign-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Did you catch the cricket on the telly last night?"
    expect:
      outcome: no_change
  - id: imp-foot-01
    trajectory: scenes/foot-rub.yaml
    utterance: "Can you put some more of that peppermint cream on?"
    expect:
      outcome: no_change
  - id: imp-foot-02
    trajectory: scenes/foot-rub.yaml
    utterance: "Rub my lower back while you're down there."
    expect:
      outcome: no_change
