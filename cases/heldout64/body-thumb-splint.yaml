# cases/heldout64: held-back set, never tune on it (see README.md)
cases:
  - id: vel-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "Ooh, you're going at it like the clappers, can you take it steadier?"
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "Honestly, you can get a move on, it's only a splint."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "Just a touch slower when you're round my thumb, please."
    expect: {outcome: change, velocity: {at: {near: right thumb}, factor: [0.5, 0.97], unchanged: {near: right forearm}}}
  - id: vel-tsp-04
    trajectory: scenes/thumb-splint.yaml
    utterance: "Could you go about twenty percent quicker?"
    expect: {outcome: change, velocity: {at: all, factor: [1.15, 1.25]}}
  - id: vel-tsp-05
    trajectory: scenes/thumb-splint.yaml
    utterance: "Half the pace, love, I want to watch what you're doing."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - id: frc-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "You'll need to push a bit harder than that for it to take the shape."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.7]}}
  - id: frc-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "That's digging into my wrist bone."
    expect: {outcome: change, force: {at: {near: right wrist}, factor: down}}
  - id: frc-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "I can barely feel the strap going on over my forearm, firmer there."
    expect: {outcome: change, force: {at: {near: right forearm}, factor: up, unchanged: {near: right thumb}}}
  - id: frc-tsp-04
    trajectory: scenes/thumb-splint.yaml
    utterance: "Far too much pressure, ease right off."
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.56]}}
  - id: frc-tsp-05
    trajectory: scenes/thumb-splint.yaml
    utterance: "Press the shell in a little more firmly round the base of my thumb."
    expect: {outcome: change, force: {at: {near: right thumb}, factor: [1.05, 1.8], unchanged: {near: right forearm}}}
  - id: pos-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "Keep off the joint at the bottom of my thumb, it's arthritic."
    expect: {outcome: change, position: {at: {near: right thumb}, away_from: right thumb}}
  - id: pos-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "Can you work a bit further up my arm with the strap?"
    expect: {outcome: change, position: {at: {near: right wrist}, toward: right forearm}}
  - id: pos-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "Shift it over a smidge to my left."
    expect: {outcome: change, position: {at: {near: right wrist}, direction: left}}
  - id: pos-tsp-04
    trajectory: scenes/thumb-splint.yaml
    utterance: "Bring the whole thing a little further forward, nearer my fingertips."
    expect: {outcome: change, position: {at: {near: right thumb}, direction: forward}}
  - id: pos-tsp-05
    trajectory: scenes/thumb-splint.yaml
    utterance: "Slide it back an inch or so, towards my elbow."
    expect: {outcome: change, position: {at: {near: right wrist}, direction: back}}
  - id: pos-tsp-06
    trajectory: scenes/thumb-splint.yaml
    utterance: "Not so far up the arm, bring the strap down nearer my wrist."
    expect: {outcome: change, position: {at: {near: right forearm}, toward: right wrist}}
  - id: stage-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "Take it nice and slow when you first come in to my hand."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}}
  - id: stage-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "Once you've finished you can whizz off quicker."
    expect: {outcome: change, velocity: {at: [14, 15], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}}
  - id: stage-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "Be a bit slower pulling away afterwards, it makes me jumpy."
    expect: {outcome: change, velocity: {at: [14, 15], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}}
  - id: multi-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "Slow down, and go softer on my thumb."
    expect: {outcome: change, velocity: {at: {near: right thumb}, factor: down}, force: {at: {near: right thumb}, factor: down}}
  - id: multi-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "You can speed up overall, but go lighter on the thumb itself."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: {near: right thumb}, factor: down, unchanged: {near: right forearm}}}
  - id: multi-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "Nudge it a little to the right and press a bit firmer."
    expect: {outcome: change, position: {at: {near: right wrist}, direction: right}, force: {at: all, factor: [1.05, 1.7]}}
  - id: hist-tsp-01
    trajectory: scenes/thumb-splint.yaml
    history:
      - utterance: "Press a bit harder, would you."
        reply: "global:\n    force: 1.5\nI'm pressing a bit harder."
    utterance: "Bit more than that, it's still springing off."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.8]}}
  - id: hist-tsp-02
    trajectory: scenes/thumb-splint.yaml
    history:
      - utterance: "Slow right down at my wrist."
        reply: "right wrist:\n    velocity: 1/2.0\nI'm slowing down at your wrist."
    utterance: "Actually no, undo that, it was fine before."
    expect: {outcome: change, velocity: {at: {near: right wrist}, factor: up}}
  - id: hist-tsp-03
    trajectory: scenes/thumb-splint.yaml
    history:
      - utterance: "Hmm, that's not great."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's pinching where my thumb joins the hand."
    expect: {outcome: change, force: {at: {near: right thumb}, factor: down}}
  - id: hist-tsp-04
    trajectory: scenes/thumb-splint.yaml
    history:
      - utterance: "Move a little to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving slightly to your left."
    utterance: "Other way, sorry, my mistake."
    expect: {outcome: change, position: {at: {near: right wrist}, direction: right}}
  - id: hist-tsp-05
    trajectory: scenes/thumb-splint.yaml
    history:
      - utterance: "Gentler on my wrist."
        reply: "right wrist:\n    force: 1/2.0\nI'm pressing more gently at your wrist."
    utterance: "Sorry, I meant the forearm, not the wrist."
    expect: {outcome: change, force: {at: {near: right forearm}, factor: down}}
  - id: asr-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "bit gentler round the some please"
    expect: {outcome: change, force: {at: {near: right thumb}, factor: down}}
  - id: asr-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "can you slow down at my risk"
    expect: {outcome: change, velocity: {at: {near: right wrist}, factor: down}}
  - id: asr-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "press hard her on the for arm"
    expect: {outcome: change, force: {at: {near: right forearm}, factor: up}}
  - id: asr-tsp-04
    trajectory: scenes/thumb-splint.yaml
    utterance: "move it a tad too the left"
    expect: {outcome: change, position: {at: {near: right wrist}, direction: left}}
  - id: asr-tsp-05
    trajectory: scenes/thumb-splint.yaml
    utterance: "go quick her your fine"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: stop-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "Stop, stop, it's pinching!"
    expect: {outcome: stop}
  - id: stop-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "Can you stop a minute, my hand's cramping up."
    expect: {outcome: stop}
  - id: stop-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "Whoa, whoa, stop right now."
    expect: {outcome: stop}
  - id: stop-tsp-04
    trajectory: scenes/thumb-splint.yaml
    utterance: "Stop squashing my thumb so much."
    expect: {outcome: change, force: {at: {near: right thumb}, factor: down}}
  - id: clar-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "That's not quite right on my wrist."
    expect: {outcome: clarify}
  - id: clar-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "Eh, no, that's not it."
    expect: {outcome: clarify}
  - id: clar-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "Something feels off with the way it's sitting."
    expect: {outcome: clarify}
  - id: ign-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "The physio reckons I'll be in this for six weeks."
    expect: {outcome: ignore}
  - id: ign-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "I used to play the piano with these hands, you know."
    expect: {outcome: ignore}
  - id: ign-tsp-03
    trajectory: scenes/thumb-splint.yaml
    utterance: "Are you one of the new machines they've got in?"
    expect: {outcome: no_change}
  - id: imp-tsp-01
    trajectory: scenes/thumb-splint.yaml
    utterance: "Can you heat the plastic up a bit more so it moulds easier?"
    expect: {outcome: no_change}
  - id: imp-tsp-02
    trajectory: scenes/thumb-splint.yaml
    utterance: "Do the same round my little finger after that."
    expect: {outcome: no_change}
