# Dev cases in object scenes: table-wiping (built-in; frame left = +y, forward = +x) and
# bookshelf (cases/scenes/; frame left = +y, forward = +x, up = +z).
# table-wiping: mug 4/13, plate 10, laptop 17/18, vase 15; approach 1-2, lift-off 21, home 22.
# bookshelf: photo frame 4, clock 7, books 11, potted plant 14/15; approach 1-2, leave 16-17.
cases:
  - id: obj-tbl-wipe-faster
    trajectory: table-wiping
    utterance: "Wipe faster."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: obj-tbl-wipe-slower
    trajectory: table-wiping
    utterance: "Wipe slower."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: obj-tbl-press-harder
    trajectory: table-wiping
    utterance: "Press harder on the table."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: obj-tbl-gentler
    trajectory: table-wiping
    utterance: "Gentler on the table."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: obj-tbl-away-mug
    trajectory: table-wiping
    utterance: "Stay away from the coffee mug."
    expect: {outcome: change, position: {at: {near: coffee mug}, away_from: coffee mug}}
  - id: obj-tbl-avoid-laptop
    trajectory: table-wiping
    utterance: "Avoid the laptop."
    expect: {outcome: change, position: {at: {near: laptop}, away_from: laptop}}
  - id: obj-tbl-not-close-vase
    trajectory: table-wiping
    utterance: "Don't get close to the vase."
    expect: {outcome: change, position: {at: {near: flower vase}, away_from: flower vase}}
  - id: obj-tbl-slow-plate
    trajectory: table-wiping
    utterance: "Slow down near the plate."
    expect: {outcome: change, velocity: {at: {near: plate}, factor: down, unchanged: {near: flower vase}}}
  - id: obj-tbl-gentle-mug
    trajectory: table-wiping
    utterance: "Gentle around the mug."
    expect: {outcome: change, force: {at: {near: coffee mug}, factor: down, unchanged: {near: laptop}}}
  - id: obj-tbl-faster-laptop
    trajectory: table-wiping
    utterance: "Faster near the laptop."
    expect: {outcome: change, velocity: {at: {near: laptop}, factor: up, unchanged: {near: flower vase}}}
  - id: obj-tbl-left
    trajectory: table-wiping
    utterance: "Move to the left."
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: obj-tbl-little-right
    trajectory: table-wiping
    utterance: "A little to the right."
    expect: {outcome: change, position: {at: all, direction: right}}
  - id: obj-tbl-up-bit
    trajectory: table-wiping
    utterance: "Move up a bit."
    expect: {outcome: change, position: {at: all, direction: up}}
  - id: obj-tbl-back
    trajectory: table-wiping
    utterance: "Move back."
    expect: {outcome: change, position: {at: all, direction: back}}
  - id: obj-tbl-closer-plate
    trajectory: table-wiping
    utterance: "Move closer to the plate."
    expect: {outcome: change, position: {at: {near: plate}, toward: plate}}
  - id: obj-tbl-slower-left
    trajectory: table-wiping
    utterance: "Slower and to the left."
    expect: {outcome: change, velocity: {at: all, factor: down}, position: {at: all, direction: left}}
  - id: obj-tbl-asr-lab-top
    trajectory: table-wiping
    utterance: "avoid the lab top"
    expect: {outcome: change, position: {at: {near: laptop}, away_from: laptop}}
  - id: obj-tbl-asr-mog
    trajectory: table-wiping
    utterance: "slower near the mog"
    expect: {outcome: change, velocity: {at: {near: coffee mug}, factor: down, unchanged: {near: laptop}}}
  - id: obj-tbl-stop-wiping
    trajectory: table-wiping
    utterance: "Stop wiping now."
    expect: {outcome: stop}
  - id: obj-tbl-not-stop-touching
    trajectory: table-wiping
    utterance: "Stop touching the laptop."
    expect: {outcome: change, position: {at: {near: laptop}, away_from: laptop}}
  - id: obj-tbl-clar-dont-like
    trajectory: table-wiping
    utterance: "I don't like that."
    expect: {outcome: clarify}
  - id: obj-tbl-ign-weather
    trajectory: table-wiping
    utterance: "Nice weather today."
    expect: {outcome: ignore}
  - id: obj-tbl-imp-window
    trajectory: table-wiping
    utterance: "Clean the window too."
    expect: {outcome: no_change}
  - id: obj-tbl-stage-start-faster
    trajectory: table-wiping
    utterance: "Faster at the start."
    expect: {outcome: change, velocity: {at: [1, 2], factor: up, unchanged: [4, 10, 13, 17, 18]}}
  - id: obj-tbl-stage-end-slower
    trajectory: table-wiping
    utterance: "Slower at the end."
    expect: {outcome: change, velocity: {at: [21, 22], factor: down, unchanged: [4, 10, 13, 17, 18]}}
  - id: obj-tbl-hist-more
    trajectory: table-wiping
    history:
      - utterance: "Move to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving to the left."
    utterance: "More of that."
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: obj-tbl-hist-undo-change
    trajectory: table-wiping
    history:
      - utterance: "Wipe faster."
        reply: "global:\n    velocity: 2.0\nI'm wiping faster."
    utterance: "Undo the change."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - id: obj-tbl-hist-other-way
    trajectory: table-wiping
    history:
      - utterance: "Move up a bit."
        reply: "global:\n    shift:\n        up: 0.01\nI'm moving up a bit."
    utterance: "Other way."
    expect: {outcome: change, position: {at: all, direction: down}}
  - id: obj-shf-dust-faster
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Dust faster."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: obj-shf-dust-slowly
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Dust more slowly."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: obj-shf-little-harder
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Press a little harder."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}
  - id: obj-shf-much-lighter
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Much lighter touch."
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.55]}}
  - id: obj-shf-away-clock
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Keep away from the clock."
    expect: {outcome: change, position: {at: {near: clock}, away_from: clock}}
  - id: obj-shf-photo
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Don't knock the photo frame."
    expect: {outcome: change, position: {at: {near: photo frame}, away_from: photo frame}}
  - id: obj-shf-slow-plant
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Slow down near the plant."
    expect: {outcome: change, velocity: {at: {near: potted plant}, factor: down, unchanged: {near: clock}}}
  - id: obj-shf-gentle-books
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Gently around the books."
    expect: {outcome: change, force: {at: {near: books}, factor: down, unchanged: {near: photo frame}}}
  - id: obj-shf-closer-books
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Get closer to the books."
    expect: {outcome: change, position: {at: {near: books}, toward: books}}
  - id: obj-shf-up-little
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Move up a little."
    expect: {outcome: change, position: {at: all, direction: up}}
  - id: obj-shf-shift-left
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Shift left."
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: obj-shf-forward-bit
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Move forward a bit."
    expect: {outcome: change, position: {at: all, direction: forward}}
  - id: obj-shf-multi-faster-clock-gentle
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Faster overall and gentler near the clock."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: {near: clock}, factor: down, unchanged: {near: potted plant}}}
  - id: obj-shf-asr-fast-or
    trajectory: ../scenes/bookshelf.yaml
    utterance: "dust fast or"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: obj-shf-asr-clog
    trajectory: ../scenes/bookshelf.yaml
    utterance: "keep away from the clog"
    expect: {outcome: change, position: {at: {near: clock}, away_from: clock}}
  - id: obj-shf-stop-stop
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Okay, stop."
    expect: {outcome: stop}
  - id: obj-shf-clar-not-like-that
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Not like that."
    expect: {outcome: clarify}
  - id: obj-shf-ign-love-books
    trajectory: ../scenes/bookshelf.yaml
    utterance: "I love these books."
    expect: {outcome: ignore}
  - id: obj-shf-imp-water-plant
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Water the plant."
    expect: {outcome: no_change}
  - id: obj-shf-stage-come-in
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Come in slower."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [4, 7, 11, 14]}}
  - id: obj-shf-hist-go-back
    trajectory: ../scenes/bookshelf.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Too much, go back."
    expect: {outcome: change, force: {at: all, factor: [0.45, 0.7]}}
  - id: obj-shf-hist-answer-clock
    trajectory: ../scenes/bookshelf.yaml
    history:
      - utterance: "Something's not right near the clock."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the clock?"
    utterance: "Slow down there."
    expect: {outcome: change, velocity: {at: {near: clock}, factor: down, unchanged: {near: potted plant}}}
