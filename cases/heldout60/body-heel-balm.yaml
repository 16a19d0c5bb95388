# cases/heldout60: held-back set, never tune on it (see README.md)
cases:
  - id: vel-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "Could you go about half the speed? My feet are terribly ticklish."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: vel-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "You can get a shift on with my feet, love, I haven't got all afternoon."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "Much slower on my left heel, that's the worse one."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: [0.3, 0.65], unchanged: {near: right heel}}
  - id: vel-heel-04
    trajectory: scenes/heel-balm.yaml
    utterance: "Speed up a little while you're on the right foot."
    expect:
      outcome: change
      velocity: {at: {near: right heel}, factor: [1.03, 1.7], unchanged: {near: left heel}}
  - id: frc-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "Ooh, that's a bit heavy-handed. Lighter, please."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "You can really work it in, these heels are like sandpaper."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "Rub it in about twenty percent harder, would you."
    expect:
      outcome: change
      force: {at: all, factor: [1.15, 1.25]}
  - id: frc-heel-04
    trajectory: scenes/heel-balm.yaml
    utterance: "Not so firm around my left ankle bone, it's a bit tender there."
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: down, unchanged: {near: right heel}}
  - id: frc-heel-05
    trajectory: scenes/heel-balm.yaml
    utterance: "Could you press a tiny bit harder on the right heel? It's the cracked one."
    expect:
      outcome: change
      force: {at: {near: right heel}, factor: [1.03, 1.7], unchanged: {near: left heel}}
  - id: pos-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "Can you shift over to the left a smidge?"
    expect:
      outcome: change
      position: {at: {near: right heel}, direction: left}
  - id: pos-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "You're rubbing a touch low, come up a bit."
    expect:
      outcome: change
      position: {at: {near: left heel}, direction: up}
  - id: pos-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "Go a bit lower, it's the very bottom of my heel that's cracked."
    expect:
      outcome: change
      position: {at: {near: right heel}, direction: down}
  - id: pos-heel-04
    trajectory: scenes/heel-balm.yaml
    utterance: "Keep away from my right ankle bone, it's bruised."
    expect:
      outcome: change
      position: {at: {near: right ankle}, away_from: right ankle}
  - id: pos-heel-05
    trajectory: scenes/heel-balm.yaml
    utterance: "On the left foot, work your way a bit further up towards the ankle."
    expect:
      outcome: change
      position: {at: {near: left heel}, toward: left ankle}
  - id: pos-heel-06
    trajectory: scenes/heel-balm.yaml
    utterance: "On the left heel you keep drifting off it, stay closer to the middle."
    expect:
      outcome: change
      position: {at: {near: left heel}, toward: left heel}
  - id: pos-heel-07
    trajectory: scenes/heel-balm.yaml
    utterance: "Could you move over to the right a wee bit?"
    expect:
      outcome: change
      position: {at: {near: left heel}, direction: right}
  - id: stage-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "Slow down when you're moving in towards my feet, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14]}
  - id: stage-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "On the way back out you can whizz off quicker."
    expect:
      outcome: change
      velocity: {at: [15, 16], factor: up, unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14]}
  - id: stage-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "You can come in quicker at the start, it's the rubbing I want slow."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14]}
  - id: multi-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "Slower and a bit softer, please, my skin's quite sore."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "Firmer on the right heel, and hurry up a bit overall."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: right heel}, factor: up, unchanged: {near: left heel}}
  - id: multi-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "Gentler, and keep off that left ankle bone."
    expect:
      outcome: change
      force: {at: all, factor: down}
      position: {at: {near: left ankle}, away_from: left ankle}
  - id: hist-heel-01
    trajectory: scenes/heel-balm.yaml
    history:
      - utterance: "Go a bit slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "A wee bit more again, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
  - id: hist-heel-02
    trajectory: scenes/heel-balm.yaml
    history:
      - utterance: "Press harder on my right heel."
        reply: "right heel:\n    force: 2.0\nI'm pressing harder on your right heel."
    utterance: "Ooh no, that's too much, put it back."
    expect:
      outcome: change
      force: {at: {near: right heel}, factor: down, unchanged: {near: left heel}}
  - id: hist-heel-03
    trajectory: scenes/heel-balm.yaml
    history:
      - utterance: "That's not right on my left heel."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your left heel?"
    utterance: "It's going too fast over it."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: down, unchanged: {near: right heel}}
  - id: hist-heel-04
    trajectory: scenes/heel-balm.yaml
    history:
      - utterance: "Shift a little to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm shifting a little to your left."
    utterance: "Oh no, sorry, wrong way, the opposite direction."
    expect:
      outcome: change
      position: {at: {near: right heel}, direction: right}
  - id: hist-heel-05
    trajectory: scenes/heel-balm.yaml
    history:
      - utterance: "Be gentler on my heel."
        reply: "right heel:\n    force: 1/2.0\nI'll be gentler on your right heel."
    utterance: "Not that one, the left heel."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down}
  - id: asr-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "can you go a bit slow her please"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "jen tler on the left heal"
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: right heel}}
  - id: asr-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "keep a way from my right uncle"
    expect:
      outcome: change
      position: {at: {near: right ankle}, away_from: right ankle}
  - id: asr-heel-04
    trajectory: scenes/heel-balm.yaml
    utterance: "press hard are on the right heal its really dry"
    expect:
      outcome: change
      force: {at: {near: right heel}, factor: up, unchanged: {near: left heel}}
  - id: asr-heel-05
    trajectory: scenes/heel-balm.yaml
    utterance: "you can go fast or on the way back"
    expect:
      outcome: change
      velocity: {at: [15, 16], factor: up, unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14]}
  - id: stop-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "Stop, stop, you're right on the crack!"
    expect:
      outcome: stop
  - id: stop-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "Hang on, can you stop a second?"
    expect:
      outcome: stop
  - id: stop-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "Could you please stop now, my foot has gone to sleep."
    expect:
      outcome: stop
  - id: stop-heel-04
    trajectory: scenes/heel-balm.yaml
    utterance: "Stop digging in so much on the left heel, would you."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: right heel}}
  - id: clar-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "Hmm, I'm not so sure about this, dear."
    expect:
      outcome: clarify
  - id: clar-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "That feels a bit funny on my right ankle."
    expect:
      outcome: clarify
  - id: clar-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "Ooh, that's not how the nurse does it."
    expect:
      outcome: clarify
  - id: ign-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "My daughter bought me this balm from the chemist."
    expect:
      outcome: ignore
  - id: ign-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "Did they say on the radio whether it will be sunny for the fete tomorrow?"
    expect:
      outcome: no_change
  - id: ign-heel-03
    trajectory: scenes/heel-balm.yaml
    utterance: "I used to dance every weekend, you know, these feet have done some miles."
    expect:
      outcome: ignore
  - id: imp-heel-01
    trajectory: scenes/heel-balm.yaml
    utterance: "While you're at it, could you rub some on my elbows?"
    expect:
      outcome: no_change
  - id: imp-heel-02
    trajectory: scenes/heel-balm.yaml
    utterance: "Can you warm the balm up a bit first?"
    expect:
      outcome: no_change
