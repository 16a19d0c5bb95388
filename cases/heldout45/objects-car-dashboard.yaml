# cases/heldout45: held-back set, never tune on it (see README.md)
cases:
  - id: obj-cdb-vel-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Could you speed up a bit? We've got to leave for the airport in twenty minutes."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-cdb-vel-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "Slow right down going round the steering wheel, the leather's cracking on it."
    expect:
      outcome: change
      velocity: {at: {near: steering wheel}, factor: down, unchanged: {near: glove box}}
  - id: obj-cdb-vel-03
    trajectory: scenes/car-dashboard.yaml
    utterance: "Honestly, you're taking forever with this dashboard."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-cdb-vel-04
    trajectory: scenes/car-dashboard.yaml
    utterance: "Can you do the whole thing at about half the speed? I want to see how you go about it."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: obj-cdb-frc-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Press a bit harder in the cup holders, there's sticky coffee in the bottom of them."
    expect:
      outcome: change
      force: {at: {near: cup holders}, factor: up, unchanged: {near: air vents}}
  - id: obj-cdb-frc-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "Go easy on the screen, those things scratch if you so much as look at them."
    expect:
      outcome: change
      force: {at: {near: sat nav screen}, factor: down, unchanged: {near: steering wheel}}
  - id: obj-cdb-frc-03
    trajectory: scenes/car-dashboard.yaml
    utterance: "You're scrubbing far too hard all over, ease off loads."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-cdb-pos-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Get right into the air vents, the dust collects in the slats."
    expect:
      outcome: change
      position: {at: {near: air vents}, toward: air vents}
  - id: obj-cdb-pos-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "Keep clear of the gear stick, I don't want it knocked out of park."
    expect:
      outcome: change
      position: {at: {near: gear stick}, away_from: gear stick}
  - id: obj-cdb-pos-03
    trajectory: scenes/car-dashboard.yaml
    utterance: "Shift over to the left a touch when you're doing the dash."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11], direction: left}
  - id: obj-cdb-pos-04
    trajectory: scenes/car-dashboard.yaml
    utterance: "Go a bit further forward, you're missing the strip along the windscreen."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11], direction: forward}
  - id: obj-cdb-pos-05
    trajectory: scenes/car-dashboard.yaml
    utterance: "Don't get so close to the phone holder, it pops off the vent if you nudge it."
    expect:
      outcome: change
      position: {at: {near: phone holder}, away_from: phone holder}
  - id: obj-cdb-pos-06
    trajectory: scenes/car-dashboard.yaml
    utterance: "You're a bit low on the steering wheel, come up a little."
    expect:
      outcome: change
      position: {at: {near: steering wheel}, direction: up}
  - id: obj-cdb-stage-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Come in more slowly at the start, you gave me a fright last time."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15]}
  - id: obj-cdb-stage-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "Once you've done the cup holders you can zip back out a lot quicker."
    expect:
      outcome: change
      velocity: {at: [16, 17], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15]}
  - id: obj-cdb-multi-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Slow down on the sat nav screen and press harder on the glove box."
    expect:
      outcome: change
      velocity: {at: {near: sat nav screen}, factor: down, unchanged: {near: glove box}}
      force: {at: {near: glove box}, factor: up, unchanged: {near: sat nav screen}}
  - id: obj-cdb-multi-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "Faster overall, and lighter on the leather of the steering wheel."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: steering wheel}, factor: down, unchanged: {near: cup holders}}
  - id: obj-cdb-multi-03
    trajectory: scenes/car-dashboard.yaml
    utterance: "A touch further right and twice as firm, please."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15], direction: right}
  - id: obj-cdb-hist-01
    trajectory: scenes/car-dashboard.yaml
    history:
      - utterance: "Slow down a bit near the vents."
        reply: "air vents:\n    velocity: 1/1.5\nI'm slowing down a little at the air vents."
    utterance: "Mm, slower still around there, if you would."
    expect:
      outcome: change
      velocity: {at: {near: air vents}, factor: down, unchanged: {near: steering wheel}}
  - id: obj-cdb-hist-02
    trajectory: scenes/car-dashboard.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Ooh, that's a bit much on the dash, put it back how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.56]}
  - id: obj-cdb-hist-03
    trajectory: scenes/car-dashboard.yaml
    history:
      - utterance: "That's not right at all."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "The gear stick. You keep knocking it, give it more room."
    expect:
      outcome: change
      position: {at: {near: gear stick}, away_from: gear stick}
  - id: obj-cdb-hist-04
    trajectory: scenes/car-dashboard.yaml
    history:
      - utterance: "Go a bit to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "Other way, love, other way."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15], direction: right}
  - id: obj-cdb-asr-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "go slow or round the stirring wheel"
    expect:
      outcome: change
      velocity: {at: {near: steering wheel}, factor: down, unchanged: {near: glove box}}
  - id: obj-cdb-asr-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "press harder on the cup hold us"
    expect:
      outcome: change
      force: {at: {near: cup holders}, factor: up, unchanged: {near: sat nav screen}}
  - id: obj-cdb-asr-03
    trajectory: scenes/car-dashboard.yaml
    utterance: "stay away from the love box please"
    expect:
      outcome: change
      position: {at: {near: glove box}, away_from: glove box}
  - id: obj-cdb-asr-04
    trajectory: scenes/car-dashboard.yaml
    utterance: "fast her round the sat map screen"
    expect:
      outcome: change
      velocity: {at: {near: sat nav screen}, factor: up, unchanged: {near: steering wheel}}
  - id: obj-cdb-stop-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Stop, stop, there's a parking ticket on the dash!"
    expect:
      outcome: stop
  - id: obj-cdb-stop-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "Right, stop now please, my husband needs the car."
    expect:
      outcome: stop
  - id: obj-cdb-stop-03
    trajectory: scenes/car-dashboard.yaml
    utterance: "Stop dawdling round the cup holders."
    expect:
      outcome: change
      velocity: {at: {near: cup holders}, factor: up, unchanged: {near: air vents}}
  - id: obj-cdb-clar-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Hmm, that's not quite what I had in mind for the steering wheel."
    expect:
      outcome: clarify
  - id: obj-cdb-clar-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "Oh, I don't like the look of that."
    expect:
      outcome: clarify
  - id: obj-cdb-clar-03
    trajectory: scenes/car-dashboard.yaml
    utterance: "Nah, that's wrong, do it differently."
    expect:
      outcome: clarify
  - id: obj-cdb-ign-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Did you put the parking permit back in the glove box, love?"
    expect:
      outcome: no_change
  - id: obj-cdb-ign-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "It's bitter out here this morning."
    expect:
      outcome: ignore
  - id: obj-cdb-imp-01
    trajectory: scenes/car-dashboard.yaml
    utterance: "Give the rear-view mirror a going-over while you're there."
    expect:
      outcome: no_change
  - id: obj-cdb-imp-02
    trajectory: scenes/car-dashboard.yaml
    utterance: "Slow down when you get to the ashtray."
    expect:
      outcome: no_change
