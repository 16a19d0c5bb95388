# cases/heldout45: held-back set, never tune on it (see README.md)
cases:
  - id: obj-tat-vel-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Pick up the pace a little, I've got a client at two."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-tat-vel-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Slow down around my machine, it's still plugged in."
    expect:
      outcome: change
      velocity: {at: {near: tattoo machine}, factor: down, unchanged: {near: green soap bottle}}
  - id: obj-tat-vel-03
    trajectory: scenes/tattoo-station.yaml
    utterance: "Three times as fast, this is painfully slow."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.4, 3.05]}
  - id: obj-tat-vel-04
    trajectory: scenes/tattoo-station.yaml
    utterance: "Could you take your time near the ink caps? They tip over dead easy."
    expect:
      outcome: change
      velocity: {at: {near: ink caps}, factor: down, unchanged: {near: power supply}}
  - id: obj-tat-frc-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Put some elbow grease into it round the rinse cup, the ink's dried on."
    expect:
      outcome: change
      force: {at: {near: rinse cup}, factor: up, unchanged: {near: ink caps}}
  - id: obj-tat-frc-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Gentler with the green soap bottle, it's one of the squeezy ones."
    expect:
      outcome: change
      force: {at: {near: green soap bottle}, factor: down, unchanged: {near: rinse cup}}
  - id: obj-tat-frc-03
    trajectory: scenes/tattoo-station.yaml
    utterance: "A little more pressure across the whole counter."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-tat-pos-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Get in closer to the power supply, there's a ring of gunk round it."
    expect:
      outcome: change
      position: {at: {near: power supply}, toward: power supply}
  - id: obj-tat-pos-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Give the ink caps a wider berth, will you?"
    expect:
      outcome: change
      position: {at: {near: ink caps}, away_from: ink caps}
  - id: obj-tat-pos-03
    trajectory: scenes/tattoo-station.yaml
    utterance: "Shift to the right a bit, you're missing a strip on that side."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], direction: right}
  - id: obj-tat-pos-04
    trajectory: scenes/tattoo-station.yaml
    utterance: "Come back towards me a little, you're not reaching the front edge."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], direction: back}
  - id: obj-tat-pos-05
    trajectory: scenes/tattoo-station.yaml
    utterance: "Go round the tattoo machine a bit further out, I don't want the cord snagging."
    expect:
      outcome: change
      position: {at: {near: tattoo machine}, away_from: tattoo machine}
  - id: obj-tat-pos-06
    trajectory: scenes/tattoo-station.yaml
    utterance: "You can get right up against the paper towel roll, doesn't matter if it gets wet."
    expect:
      outcome: change
      position: {at: {near: paper towel roll}, toward: paper towel roll}
  - id: obj-tat-stage-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Once you've finished wiping you can head off a lot quicker."
    expect:
      outcome: change
      velocity: {at: [17, 18, 19], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-tat-stage-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Ease up on the speed as you come over to the counter."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-tat-multi-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Quicker overall, and lighter pressure round the machine."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: tattoo machine}, factor: down, unchanged: {near: green soap bottle}}
  - id: obj-tat-multi-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Get in closer to the soap bottle and scrub harder there, it's all sticky."
    expect:
      outcome: change
      force: {at: {near: green soap bottle}, factor: up, unchanged: {near: rinse cup}}
      position: {at: {near: green soap bottle}, toward: green soap bottle}
  - id: obj-tat-multi-03
    trajectory: scenes/tattoo-station.yaml
    utterance: "Half the speed and shift forward a little, you keep missing the back edge."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], direction: forward}
  - id: obj-tat-hist-01
    trajectory: scenes/tattoo-station.yaml
    history:
      - utterance: "Go slower near the rinse cup."
        reply: "rinse cup:\n    velocity: 1/2.0\nI'm slowing down near the rinse cup."
    utterance: "Actually, forget I said that, it was fine before."
    expect:
      outcome: change
      velocity: {at: {near: rinse cup}, factor: up, unchanged: {near: ink caps}}
  - id: obj-tat-hist-02
    trajectory: scenes/tattoo-station.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Ooh, go on, a smidge more on the pressure."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-tat-hist-03
    trajectory: scenes/tattoo-station.yaml
    history:
      - utterance: "Hmm, I'm not sure about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Just be softer on the counter, it's brushed steel."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-tat-hist-04
    trajectory: scenes/tattoo-station.yaml
    history:
      - utterance: "Stay away from the power supply."
        reply: "power supply:\n    attract: 1/2.0\nI'm keeping away from the power supply."
    utterance: "Sorry, I meant the paper towels, not the power supply."
    expect:
      outcome: change
      position: {at: {near: paper towel roll}, away_from: paper towel roll}
  - id: obj-tat-asr-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "slower near the in caps"
    expect:
      outcome: change
      velocity: {at: {near: ink caps}, factor: down, unchanged: {near: power supply}}
  - id: obj-tat-asr-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "more pressure by the rinse cop"
    expect:
      outcome: change
      force: {at: {near: rinse cup}, factor: up, unchanged: {near: green soap bottle}}
  - id: obj-tat-asr-03
    trajectory: scenes/tattoo-station.yaml
    utterance: "keep away from the to to machine"
    expect:
      outcome: change
      position: {at: {near: tattoo machine}, away_from: tattoo machine}
  - id: obj-tat-asr-04
    trajectory: scenes/tattoo-station.yaml
    utterance: "go fast or buy the paper tower role"
    expect:
      outcome: change
      velocity: {at: {near: paper towel roll}, factor: up, unchanged: {near: ink caps}}
  - id: obj-tat-stop-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Stop! I've left my stencil on there!"
    expect:
      outcome: stop
  - id: obj-tat-stop-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Please stop, the client's back early."
    expect:
      outcome: stop
  - id: obj-tat-stop-03
    trajectory: scenes/tattoo-station.yaml
    utterance: "Stop being so heavy-handed near the power supply."
    expect:
      outcome: change
      force: {at: {near: power supply}, factor: down, unchanged: {near: ink caps}}
  - id: obj-tat-clar-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Eh, that's not how I'd do the ink caps."
    expect:
      outcome: clarify
  - id: obj-tat-clar-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Hmm. Nope. Something's not right there."
    expect:
      outcome: clarify
  - id: obj-tat-clar-03
    trajectory: scenes/tattoo-station.yaml
    utterance: "That's making me a bit nervous, that."
    expect:
      outcome: clarify
  - id: obj-tat-ign-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Did you see the flash sheet Dave drew last night?"
    expect:
      outcome: ignore
  - id: obj-tat-ign-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Mm, this playlist is proper good."
    expect:
      outcome: ignore
  - id: obj-tat-imp-01
    trajectory: scenes/tattoo-station.yaml
    utterance: "Give the autoclave a wipe while you're at it."
    expect:
      outcome: no_change
  - id: obj-tat-imp-02
    trajectory: scenes/tattoo-station.yaml
    utterance: "Go slower past the stencil printer."
    expect:
      outcome: no_change
