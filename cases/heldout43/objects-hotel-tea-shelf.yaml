# cases/heldout43: held-back set, never tune on it (see README.md)
cases:
  - id: obj-htl-vel-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Can you speed it up a bit? I've got a taxi booked for ten."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-htl-vel-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Whoa, that's far too quick for me to keep an eye on, bring it right down."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: obj-htl-vel-03
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Halve your speed, love."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: obj-htl-vel-04
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Take the bit by the kettle a little slower."
    expect:
      outcome: change
      velocity: {at: {near: kettle}, factor: down, unchanged: [7, 8, 9, 10, 19, 20]}
  - id: obj-htl-frc-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "There's a sticky ring on there from someone's wine, really put your back into it."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: obj-htl-frc-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Not so much elbow grease, that top's only a veneer."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-htl-frc-03
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Scrub harder where the tea tray sits, something's been spilt under it."
    expect:
      outcome: change
      force: {at: {near: tea tray}, factor: up, unchanged: [3, 4, 5, 14, 15, 16]}
  - id: obj-htl-pos-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Mind the glasses, you're nearly knocking them flying."
    expect:
      outcome: change
      position: {at: {near: water glasses}, away_from: water glasses}
  - id: obj-htl-pos-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "You're missing the crumbs round the coffee pods, get in a bit tighter."
    expect:
      outcome: change
      position: {at: {near: coffee pods}, toward: coffee pods}
  - id: obj-htl-pos-03
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Nudge it over to the right a bit."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], direction: right}
  - id: obj-htl-pos-04
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Come back towards me a few centimetres, you're doing the wall, not the shelf."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], direction: back}
  - id: obj-htl-pos-05
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Raise it a fraction, the cloth keeps catching on the lip."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], direction: up}
  - id: obj-htl-pos-06
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Stay further away from the ice bucket, it's dripping everywhere."
    expect:
      outcome: change
      position: {at: {near: ice bucket}, away_from: ice bucket}
  - id: obj-htl-stage-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "When you're heading over to start, you can go a little quicker."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]}
  - id: obj-htl-stage-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Slow down as you pull back out at the end."
    expect:
      outcome: change
      velocity: {at: [21, 22], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]}
  - id: obj-htl-multi-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Faster and harder, it's only a shelf, you won't break it."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: obj-htl-multi-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Keep clear of the kettle and go softer by the menu."
    expect:
      outcome: change
      position: {at: {near: kettle}, away_from: kettle}
      force: {at: {near: room service menu}, factor: down, unchanged: [3, 4, 5, 13, 14, 15, 16, 17]}
  - id: obj-htl-multi-03
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Go slower round the remote, and push a bit less overall."
    expect:
      outcome: change
      velocity: {at: {near: TV remote}, factor: down, unchanged: [3, 4, 13, 14, 15, 16, 17]}
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-htl-hist-01
    trajectory: scenes/hotel-tea-shelf.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "That's overdoing it now, ease off a touch."
    expect:
      outcome: change
      force: {at: all, factor: [0.5, 0.95]}
  - id: obj-htl-hist-02
    trajectory: scenes/hotel-tea-shelf.yaml
    history:
      - utterance: "Go slower by the ice bucket."
        reply: "ice bucket:\n    velocity: 1/2.0\nI'm slowing down near the ice bucket."
    utterance: "Same again by the glasses."
    expect:
      outcome: change
      velocity: {at: {near: water glasses}, factor: down, unchanged: [7, 8, 9]}
  - id: obj-htl-hist-03
    trajectory: scenes/hotel-tea-shelf.yaml
    history:
      - utterance: "Go right up close to the tea tray."
        reply: "tea tray:\n    attract: 2.0\nI'm moving closer to the tea tray."
    utterance: "Other way, I meant further from it."
    expect:
      outcome: change
      position: {at: {near: tea tray}, away_from: tea tray}
  - id: obj-htl-hist-04
    trajectory: scenes/hotel-tea-shelf.yaml
    history:
      - utterance: "Hang on, that's not right by the remote."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the TV remote?"
    utterance: "You keep shoving it about, don't go so near."
    expect:
      outcome: change
      position: {at: {near: TV remote}, away_from: TV remote}
  - id: obj-htl-asr-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "slow down near the cattle"
    expect:
      outcome: change
      velocity: {at: {near: kettle}, factor: down, unchanged: [7, 8, 9, 10, 19, 20]}
  - id: obj-htl-asr-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "keep off the eyes bucket"
    expect:
      outcome: change
      position: {at: {near: ice bucket}, away_from: ice bucket}
  - id: obj-htl-asr-03
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "press hard are on the tea tree"
    expect:
      outcome: change
      force: {at: {near: tea tray}, factor: up, unchanged: [3, 4, 14, 15]}
  - id: obj-htl-asr-04
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "go gentle are by the room service men you"
    expect:
      outcome: change
      force: {at: {near: room service menu}, factor: down, unchanged: [3, 4, 5, 13, 14, 15, 16, 17]}
  - id: obj-htl-stop-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Stop! Stop, my phone's still on there."
    expect:
      outcome: stop
  - id: obj-htl-stop-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Can you stop for a sec, someone's knocking at the door."
    expect:
      outcome: stop
  - id: obj-htl-stop-03
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Stop bashing into the coffee pods."
    expect:
      outcome: change
      position: {at: {near: coffee pods}, away_from: coffee pods}
  - id: obj-htl-clar-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Erm, that's not what housekeeping normally does."
    expect:
      outcome: clarify
  - id: obj-htl-clar-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "I don't like what you're doing near the kettle."
    expect:
      outcome: clarify
  - id: obj-htl-clar-03
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Nah, could you do it a different way?"
    expect:
      outcome: clarify
  - id: obj-htl-ign-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "The view from this room is amazing, you can see right across the harbour."
    expect:
      outcome: ignore
  - id: obj-htl-ign-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Yes Mum, I'll ring you back after breakfast."
    expect:
      outcome: ignore
  - id: obj-htl-imp-01
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Be careful round the trouser press."
    expect:
      outcome: no_change
  - id: obj-htl-imp-02
    trajectory: scenes/hotel-tea-shelf.yaml
    utterance: "Go a bit slower past the hairdryer, its cord's all over the place."
    expect:
      outcome: no_change
