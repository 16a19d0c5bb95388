# cases/heldout63: held-back set, never tune on it (see README.md)
# part B: postop-knee-icing (assistive, body); trajectory: scenes/postop-knee-icing.yaml
cases:
  - id: vel-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Slow down a bit, love, there's no rush."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "You're whizzing that about, it's making me nervous."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Could you get a move on? I want to catch the news at six."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-kice-04
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Take it a lot slower when you're going over the knee itself."
    expect:
      outcome: change
      velocity: {at: {near: right knee}, factor: [0.25, 0.7], unchanged: {near: right thigh}}
  - id: vel-kice-05
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Can you do it at half that pace?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: frc-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Ooh, that's pressing right on the wound, lighter please."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: down}
  - id: frc-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "You can push it on a bit firmer, I can hardly feel the cold through it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Much softer on the thigh, it's bruised from the tourniquet."
    expect:
      outcome: change
      force: {at: {near: right thigh}, factor: [0.25, 0.7], unchanged: {near: right knee}}
  - id: frc-kice-04
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "A bit more pressure on the knee, but leave the thigh as it is."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: [1.02, 1.7], unchanged: {near: right thigh}}
  - id: frc-kice-05
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Ease up on the pressure just a tiny bit."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: pos-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "The swelling's more above the kneecap, can you work a bit further up my leg?"
    expect:
      outcome: change
      position: {at: {near: right knee}, toward: right thigh}
  - id: pos-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "When you're on the knee, come down a little towards my shin, that's where it's puffy."
    expect:
      outcome: change
      position: {at: {near: right knee}, toward: right shin}
  - id: pos-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "You're creeping up towards my hip on that top bit, keep away from there."
    expect:
      outcome: change
      position: {at: [10], away_from: right hip}
  - id: pos-kice-04
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Keep it on the kneecap itself, you keep slipping off the sides."
    expect:
      outcome: change
      position: {at: {near: right knee}, toward: right knee}
  - id: pos-kice-05
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Not bang on the kneecap, the stitches are there, keep a little bit away from it."
    expect:
      outcome: change
      position: {at: {near: right knee}, away_from: right knee}
  - id: pos-kice-06
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "On the thigh part, go a touch higher up, nearer the top of my leg."
    expect:
      outcome: change
      position: {at: {near: right thigh}, toward: right hip}
  - id: stage-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Come in slower, I don't like it swooping down at me."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 9, 10, 11, 12]}
  - id: stage-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Once you've finished you can whip it away quicker."
    expect:
      outcome: change
      velocity: {at: [13, 14, 15], factor: up, unchanged: [3, 4, 5, 6, 7, 9, 10, 11, 12]}
  - id: stage-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Could you slow down on the way back out? It keeps catching the blanket."
    expect:
      outcome: change
      velocity: {at: [13, 14, 15], factor: down, unchanged: [3, 4, 5, 6, 7, 9, 10, 11, 12]}
  - id: multi-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Slower and a bit lighter, it's still very tender."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Gentler on the knee, but you can speed up on the thigh."
    expect:
      outcome: change
      velocity: {at: {near: right thigh}, factor: up, unchanged: {near: right knee}}
      force: {at: {near: right knee}, factor: down, unchanged: {near: right thigh}}
  - id: multi-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Press a bit firmer and shift it down towards my shin."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: [1.02, 1.7]}
      position: {at: {near: right knee}, toward: right shin}
  - id: hist-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    history:
      - utterance: "Lighter, please."
        reply: "global:\n    force: 1/2.0\nI'm pressing more lightly."
    utterance: "Even lighter than that, it's still a lot."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Oops, no, that's too quick for my liking, put it back how you had it."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: hist-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    history:
      - utterance: "Slow down near my knee."
        reply: "right knee:\n    velocity: 1/2.0\nI'm slowing down at your knee."
    utterance: "Sorry, pet, I meant up on my thigh, the knee's fine as it was."
    expect:
      outcome: change
      velocity: {at: {near: right thigh}, factor: down}
  - id: hist-kice-04
    trajectory: scenes/postop-knee-icing.yaml
    history:
      - utterance: "Hmm, that's not quite right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's sort of digging in, not so hard."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-kice-05
    trajectory: scenes/postop-knee-icing.yaml
    history:
      - utterance: "Press a little harder on my thigh."
        reply: "right thigh:\n    force: 1.5\nI'm pressing a little harder on your thigh."
    utterance: "Yes, a touch more than that."
    expect:
      outcome: change
      force: {at: {near: right thigh}, factor: [1.02, 1.7], unchanged: {near: right knee}}
  - id: asr-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "slow her round my need"
    expect:
      outcome: change
      velocity: {at: {near: right knee}, factor: down}
  - id: asr-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "could you be gentle or it stings a bit"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "go faster on the thai please"
    expect:
      outcome: change
      velocity: {at: {near: right thigh}, factor: up}
  - id: asr-kice-04
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "a bit harder on the knee cab"
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: [1.02, 1.7]}
  - id: asr-kice-05
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "fast or when you're going back"
    expect:
      outcome: change
      velocity: {at: [13, 14, 15], factor: up, unchanged: [3, 4, 5, 6, 7, 9, 10, 11, 12]}
  - id: stop-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Stop, stop, that's my stitches!"
    expect:
      outcome: stop
  - id: stop-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Okay, please stop now, I think that's enough for today."
    expect:
      outcome: stop
  - id: stop-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Hang on, stop, I need the toilet."
    expect:
      outcome: stop
  - id: stop-kice-04
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Can you stop leaning on my leg like it's a cushion?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: clar-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Hmm, the ward nurse never did it quite like that."
    expect:
      outcome: clarify
  - id: clar-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Something about that feels off on my knee."
    expect:
      outcome: clarify
  - id: clar-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Ugh, I don't know, it's just wrong somehow."
    expect:
      outcome: clarify
  - id: ign-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "The physio reckons I'll be walking properly in six weeks."
    expect:
      outcome: ignore
  - id: ign-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "My daughter's popping round at four with the shopping."
    expect:
      outcome: ignore
  - id: ign-kice-03
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Has the window cleaner been round yet this morning, do you know?"
    expect:
      outcome: no_change
  - id: imp-kice-01
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Can you make the ice pack a bit less freezing?"
    expect:
      outcome: no_change
  - id: imp-kice-02
    trajectory: scenes/postop-knee-icing.yaml
    utterance: "Could you do my elbow after this? It's been aching."
    expect:
      outcome: no_change
