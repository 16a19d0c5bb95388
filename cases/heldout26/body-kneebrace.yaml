# cases/heldout26: held-back set, never tune on it (see README.md)
# Scene: pressing the straps of a hinged knee brace closed, seated (no frame).
cases:
  - id: vel-brace-no-hurry-01
    trajectory: scenes/knee-brace.yaml
    utterance: "Slow it down a bit, I'm not in any hurry."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-brace-physio-02
    trajectory: scenes/knee-brace.yaml
    utterance: "Quicker please, the physio's coming at ten."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-brace-kneecap-slow-03
    trajectory: scenes/knee-brace.yaml
    utterance: "Go slowly over the kneecap itself."
    expect:
      outcome: change
      velocity: {at: {near: left knee}, factor: down, unchanged: {near: left thigh}}
  - id: vel-brace-half-shin-04
    trajectory: scenes/knee-brace.yaml
    utterance: "Half as fast down on the shin strap, please."
    expect:
      outcome: change
      velocity: {at: {closest: left shin, count: 4}, factor: [0.45, 0.6], unchanged: {near: left thigh}}
  - id: vel-brace-thigh-faster-05
    trajectory: scenes/knee-brace.yaml
    utterance: "You can go a good bit faster up on the thigh."
    expect:
      outcome: change
      velocity: {at: {near: left thigh}, factor: up, unchanged: {near: left shin}}
  - id: frc-brace-not-sticking-01
    trajectory: scenes/knee-brace.yaml
    utterance: "Press the straps down firmer, they're not sticking."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-brace-far-too-tight-02
    trajectory: scenes/knee-brace.yaml
    utterance: "That's far too tight, ease right off."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-brace-swollen-knee-03
    trajectory: scenes/knee-brace.yaml
    utterance: "Lighter on my knee, it's still swollen from the op."
    expect:
      outcome: change
      force: {at: {near: left knee}, factor: down, unchanged: {near: left thigh}}
  - id: frc-brace-thigh-firmer-04
    trajectory: scenes/knee-brace.yaml
    utterance: "A little firmer on the thigh strap."
    expect:
      outcome: change
      force: {at: {closest: left thigh, count: 4}, factor: [1.05, 1.6], unchanged: {near: left shin}}
  - id: frc-brace-carer-bruises-05
    trajectory: scenes/knee-brace.yaml
    utterance: "Don't press so hard on her shin, she bruises easily."
    expect:
      outcome: change
      force: {at: {near: left shin}, factor: down, unchanged: {near: left thigh}}
  - id: pos-brace-strap-up-knee-01
    trajectory: scenes/knee-brace.yaml
    utterance: "Bring that bottom strap up a bit nearer my knee."
    expect:
      outcome: change
      position: {at: {near: left shin}, toward: left knee}
  - id: pos-brace-off-kneecap-02
    trajectory: scenes/knee-brace.yaml
    utterance: "Keep off my kneecap as much as you can, it's tender."
    expect:
      outcome: change
      position: {at: {near: left knee}, away_from: left knee}
  - id: pos-brace-top-strap-lower-03
    trajectory: scenes/knee-brace.yaml
    utterance: "Put the top strap a bit lower, closer to the knee."
    expect:
      outcome: change
      position: {at: {near: left thigh}, toward: left knee}
  - id: pos-brace-down-leg-04
    trajectory: scenes/knee-brace.yaml
    utterance: "Move down my leg a little on the shin, it's sitting too high."
    expect:
      outcome: change
      position: {at: {near: left shin}, toward: left ankle}
  - id: pos-brace-drifting-thigh-05
    trajectory: scenes/knee-brace.yaml
    utterance: "Stay nearer my thigh, you keep drifting off it."
    expect:
      outcome: change
      position: {at: {near: left thigh}, toward: left thigh}
  - id: stage-brace-jumpy-start-01
    trajectory: scenes/knee-brace.yaml
    utterance: "Slower when you first come at my leg, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: stage-brace-off-quicker-02
    trajectory: scenes/knee-brace.yaml
    utterance: "Off you go quicker once the straps are done."
    expect:
      outcome: change
      velocity: {at: [15, 16, 17], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: stage-brace-come-over-faster-03
    trajectory: scenes/knee-brace.yaml
    utterance: "You can come over a bit faster, it's only the strapping that needs to be slow."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: stage-brace-gently-after-04
    trajectory: scenes/knee-brace.yaml
    utterance: "Move away nice and gently afterwards, my leg's still stiff."
    expect:
      outcome: change
      velocity: {at: [15, 16, 17], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: multi-brace-faster-harder-01
    trajectory: scenes/knee-brace.yaml
    utterance: "Faster, and press a bit harder while you're at it."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-brace-easy-knee-quick-straps-02
    trajectory: scenes/knee-brace.yaml
    utterance: "Go easier on my knee and a little quicker on the straps."
    expect:
      outcome: change
      velocity: {at: [4, 5, 6, 7, 11, 12, 13, 14], factor: [1.05, 1.6], unchanged: {near: left knee}}
      force: {at: {near: left knee}, factor: down, unchanged: {near: left thigh}}
  - id: multi-brace-slow-thigh-off-knee-03
    trajectory: scenes/knee-brace.yaml
    utterance: "Slow down over the thigh, and stay a bit further from my kneecap."
    expect:
      outcome: change
      velocity: {at: {near: left thigh}, factor: down, unchanged: {near: left shin}}
      position: {at: {near: left knee}, away_from: left knee}
  - id: multi-brace-slow-in-gentle-straps-04
    trajectory: scenes/knee-brace.yaml
    utterance: "Slower on the way in, and gentler with the straps."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
      force: {at: all, factor: down}
  - id: hist-brace-wee-bit-more-01
    trajectory: scenes/knee-brace.yaml
    history:
      - utterance: "Firmer, please."
        reply: "global:\n    force: 1.5\nI'm pressing a bit firmer."
    utterance: "A wee bit more, it's still loose."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-brace-forget-that-02
    trajectory: scenes/knee-brace.yaml
    history:
      - utterance: "Slow down around my knee."
        reply: "left knee:\n    velocity: 1/2.0\nI'm slowing down around your knee."
    utterance: "Forget that, go back to the speed you had."
    expect:
      outcome: change
      velocity: {at: {near: left knee}, factor: [1.6, 2.2], unchanged: {near: left thigh}}
  - id: hist-brace-answer-shin-03
    trajectory: scenes/knee-brace.yaml
    history:
      - utterance: "That's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's pressing too hard on my shin."
    expect:
      outcome: change
      force: {at: {near: left shin}, factor: down, unchanged: {near: left thigh}}
  - id: hist-brace-meant-shin-04
    trajectory: scenes/knee-brace.yaml
    history:
      - utterance: "Gentler on my thigh."
        reply: "left thigh:\n    force: 1/2.0\nI'm being gentler on your thigh."
    utterance: "Sorry, I meant the shin, not the thigh."
    expect:
      outcome: change
      force: {at: {near: left shin}, factor: down}
  - id: hist-brace-same-again-05
    trajectory: scenes/knee-brace.yaml
    history:
      - utterance: "Move away faster afterwards."
        reply: "waypoint 15:\n    velocity: 1.5\nwaypoint 16:\n    velocity: 1.5\nwaypoint 17:\n    velocity: 1.5\nI'll move away faster afterwards."
    utterance: "Same again, a bit quicker still."
    expect:
      outcome: change
      velocity: {at: [15, 16, 17], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}
  - id: asr-brace-softer-need-01
    trajectory: scenes/knee-brace.yaml
    utterance: "softer on my need please"
    expect:
      outcome: change
      force: {at: {near: left knee}, factor: down, unchanged: {near: left thigh}}
  - id: asr-brace-firm-or-thy-02
    trajectory: scenes/knee-brace.yaml
    utterance: "press firm or on the thy strap"
    expect:
      outcome: change
      force: {at: {near: left thigh}, factor: up, unchanged: {near: left shin}}
  - id: asr-brace-slow-or-03
    trajectory: scenes/knee-brace.yaml
    utterance: "can you go slow or please"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-brace-rough-shine-04
    trajectory: scenes/knee-brace.yaml
    utterance: "you're to rough on my shine"
    expect:
      outcome: change
      force: {at: {near: left shin}, factor: down, unchanged: {near: left thigh}}
  - id: stop-brace-pinching-01
    trajectory: scenes/knee-brace.yaml
    utterance: "Stop! It's pinching the back of my knee."
    expect:
      outcome: stop
  - id: stop-brace-check-myself-02
    trajectory: scenes/knee-brace.yaml
    utterance: "Please stop, I want to check it myself."
    expect:
      outcome: stop
  - id: stop-brace-not-so-fast-knee-03
    trajectory: scenes/knee-brace.yaml
    utterance: "Stop going so fast round my knee."
    expect:
      outcome: change
      velocity: {at: {near: left knee}, factor: down, unchanged: {near: left thigh}}
  - id: stop-brace-when-you-stop-04
    trajectory: scenes/knee-brace.yaml
    utterance: "When you stop, I'll try standing up on it."
    expect:
      outcome: no_change
  - id: clar-brace-nurse-01
    trajectory: scenes/knee-brace.yaml
    utterance: "Hmm, that isn't how the district nurse does it."
    expect:
      outcome: clarify
  - id: clar-brace-thigh-feeling-02
    trajectory: scenes/knee-brace.yaml
    utterance: "I don't like that feeling on my thigh."
    expect:
      outcome: clarify
  - id: clar-brace-not-like-that-03
    trajectory: scenes/knee-brace.yaml
    utterance: "No, no, not like that, dear."
    expect:
      outcome: clarify
  - id: ign-brace-march-op-01
    trajectory: scenes/knee-brace.yaml
    utterance: "I had this knee done in March, you know."
    expect:
      outcome: ignore
  - id: ign-brace-taxi-02
    trajectory: scenes/knee-brace.yaml
    utterance: "Dave, the taxi's coming at half past, isn't it?"
    expect:
      outcome: ignore
  - id: ign-brace-feels-better-03
    trajectory: scenes/knee-brace.yaml
    utterance: "My knee feels so much better with this thing on."
    expect:
      outcome: ignore
  - id: imp-brace-size-bigger-01
    trajectory: scenes/knee-brace.yaml
    utterance: "Can you make the brace a size bigger?"
    expect:
      outcome: no_change
  - id: imp-brace-hip-too-02
    trajectory: scenes/knee-brace.yaml
    utterance: "Do my hip as well while you're at it."
    expect:
      outcome: no_change
