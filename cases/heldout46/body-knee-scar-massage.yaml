# cases/heldout46: held-back set, never tune on it (see README.md)
cases:
  - id: vel-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Ooh, could you take it a bit slower? It's still quite tender."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: vel-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "You're rushing it, love."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Honestly, you can speed up, I'm not made of glass."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-knee-04
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Go about half the speed you're doing now."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-knee-05
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Slower over the kneecap itself, please."
    expect:
      outcome: change
      velocity: {at: {near: right knee}, factor: down, unchanged: [3, 4, 7, 8]}
  - id: frc-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Press a little firmer, it needs working into."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "That's a lot of pressure for a fresh scar."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Can you ease off right over the knee? The thigh end's fine."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: down, unchanged: {near: right thigh}}
  - id: frc-knee-04
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Push a good bit harder on the thigh, that's where it's tightest."
    expect:
      outcome: change
      force: {at: {near: right thigh}, factor: up, unchanged: {near: right knee}}
  - id: frc-knee-05
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "A bit lighter on the shin, there's not much padding over the bone."
    expect:
      outcome: change
      force: {at: {near: right shin}, factor: down, unchanged: {near: right knee}}
  - id: pos-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Could you work a little nearer the kneecap?"
    expect:
      outcome: change
      position: {at: {near: right knee}, toward: right knee}
  - id: pos-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Keep off the actual kneecap, it's still swollen."
    expect:
      outcome: change
      position: {at: {near: right knee}, away_from: right knee}
  - id: pos-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Shift over a touch to my left, the tight bit's more on that side."
    expect:
      outcome: change
      position: {at: {near: right knee}, direction: left}
  - id: pos-knee-04
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Bit more to the right, if you can."
    expect:
      outcome: change
      position: {at: {near: right knee}, direction: right}
  - id: pos-knee-05
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "When you're on the knee, take it further up my leg."
    expect:
      outcome: change
      position: {at: {near: right knee}, toward: right thigh}
  - id: pos-knee-06
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "On the shin part, carry on a bit further down my leg."
    expect:
      outcome: change
      position: {at: {near: right shin}, toward: right ankle}
  - id: stage-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Can you come in slower before you start? It makes me jump."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: {near: right knee}}
  - id: stage-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "When you've finished you can whizz off a bit quicker."
    expect:
      outcome: change
      velocity: {at: [26], factor: up, unchanged: {near: right shin}}
  - id: stage-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Going in you can move quicker, it's the rubbing I want slow."
    expect:
      outcome: change
      velocity: {at: [2], factor: up, unchanged: {near: right thigh}}
  - id: multi-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Slower, and a touch gentler with it, please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.5, 0.95]}
  - id: multi-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Speed up a little, and press harder on the shin."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: right shin}, factor: up, unchanged: {near: right knee}}
  - id: multi-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Go gentler over the kneecap and shift it a little to the right."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: down, unchanged: {near: right thigh}}
      position: {at: {near: right knee}, direction: right}
  - id: hist-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "That's better, a smidge more again."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: hist-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    history:
      - utterance: "Slow down over the knee."
        reply: "right knee:\n    velocity: 1/2.0\nI'm slowing down over your knee."
    utterance: "Hmm, no, put that back how it was."
    expect:
      outcome: change
      velocity: {at: {near: right knee}, factor: up, unchanged: {near: right thigh}}
  - id: hist-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    history:
      - utterance: "Move to the left a bit."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
    utterance: "No, that's the wrong side, go the other way."
    expect:
      outcome: change
      position: {at: {near: right knee}, direction: right}
  - id: hist-knee-04
    trajectory: scenes/knee-scar-massage.yaml
    history:
      - utterance: "Gentler on my shin."
        reply: "right shin:\n    force: 1/2.0\nI'm being gentler on your shin."
    utterance: "Sorry, I meant the knee, not the shin."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: down}
  - id: hist-knee-05
    trajectory: scenes/knee-scar-massage.yaml
    history:
      - utterance: "Ooh, not like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's just a bit quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: asr-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "slow dan a bit please it's sore"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "press harbour on the thigh"
    expect:
      outcome: change
      force: {at: {near: right thigh}, factor: up, unchanged: {near: right knee}}
  - id: asr-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "less pressure on my chin please"
    expect:
      outcome: change
      force: {at: {near: right shin}, factor: down, unchanged: {near: right knee}}
  - id: asr-knee-04
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "can you go a tad fast or"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: asr-knee-05
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "move a little to the lift please"
    expect:
      outcome: change
      position: {at: {near: right knee}, direction: left}
  - id: stop-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Stop, stop, it's pulling on the scab."
    expect:
      outcome: stop
  - id: stop-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Okay, that's enough now, please stop."
    expect:
      outcome: stop
  - id: stop-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Ow, that hurts, stop now."
    expect:
      outcome: stop
  - id: stop-knee-04
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Can you stop digging in on the shin bone?"
    expect:
      outcome: change
      force: {at: {near: right shin}, factor: down, unchanged: {near: right knee}}
  - id: clar-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Hmm, I'm not sure I like that, pet."
    expect:
      outcome: clarify
  - id: clar-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Something feels off around the knee."
    expect:
      outcome: clarify
  - id: clar-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "No... not like that, dear."
    expect:
      outcome: clarify
  - id: ign-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "The physio reckons I'll be walking to the shops by spring."
    expect:
      outcome: ignore
  - id: ign-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Did you catch the snooker last night?"
    expect:
      outcome: no_change
  - id: ign-knee-03
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "My daughter's bringing fish and chips round tonight."
    expect:
      outcome: ignore
  - id: imp-knee-01
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "Could you warm the oil up in your hands first? It's freezing."
    expect:
      outcome: no_change
  - id: imp-knee-02
    trajectory: scenes/knee-scar-massage.yaml
    utterance: "While you're at it, give my left foot a rub too."
    expect:
      outcome: no_change
