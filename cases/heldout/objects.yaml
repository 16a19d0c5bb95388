# Held-back cases in object scenes: table-wiping (built-in; frame left = +y, forward = +x) and
# kitchen-counter (cases/scenes/, never used in dev; its frame is turned: left = -y, forward = -x).
# table-wiping: mug 4/13, plate 10, laptop 17/18, vase 15; approach 1-2, lift-off 21, home 22.
# kitchen-counter: sink 3, stove 8, cutting board 11/12, kettle 15/21, fruit bowl 20; approach 1-2.
cases:
  - id: obj-tbl-little-faster
    trajectory: table-wiping
    utterance: "Wipe a little faster."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: obj-tbl-knock-over
    trajectory: table-wiping
    utterance: "Slow down, you'll knock something over."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: obj-tbl-scrub-harder
    trajectory: table-wiping
    utterance: "Scrub the table harder."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: obj-tbl-lighter-strokes
    trajectory: table-wiping
    utterance: "Lighter strokes, please."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: obj-tbl-clear-of-mug
    trajectory: table-wiping
    utterance: "Keep clear of the mug."
    expect: {outcome: change, position: {at: {near: coffee mug}, away_from: coffee mug}}
  - id: obj-tbl-away-laptop
    trajectory: table-wiping
    utterance: "Careful, stay away from the laptop."
    expect: {outcome: change, position: {at: {near: laptop}, away_from: laptop}}
  - id: obj-tbl-closer-plate
    trajectory: table-wiping
    utterance: "Get closer to the plate."
    expect: {outcome: change, position: {at: {near: plate}, toward: plate}}
  - id: obj-tbl-slow-flowers
    trajectory: table-wiping
    utterance: "Go slowly near the flowers."
    expect: {outcome: change, velocity: {at: {near: flower vase}, factor: down, unchanged: {near: plate}}}
  - id: obj-tbl-light-laptop
    trajectory: table-wiping
    utterance: "Press lightly around the laptop."
    expect: {outcome: change, force: {at: {near: laptop}, factor: down, unchanged: {near: plate}}}
  - id: obj-tbl-shift-left
    trajectory: table-wiping
    utterance: "Shift a bit to the left."
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: obj-tbl-further-forward
    trajectory: table-wiping
    utterance: "Move further forward."
    expect: {outcome: change, position: {at: all, direction: forward}}
  - id: obj-tbl-little-higher
    trajectory: table-wiping
    utterance: "Move a little higher."
    expect: {outcome: change, position: {at: all, direction: up}}
  - id: obj-tbl-right-few-cm
    trajectory: table-wiping
    utterance: "Over to the right by a few centimetres."
    expect: {outcome: change, position: {at: all, direction: right}}
  - id: obj-tbl-slow-mugs
    trajectory: table-wiping
    utterance: "Slow down around the mugs."
    expect: {outcome: change, velocity: {at: {near: coffee mug}, factor: down, unchanged: {near: laptop}}}
  - id: obj-tbl-faster-harder-plate
    trajectory: table-wiping
    utterance: "Faster, and press harder on the plate."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: {near: plate}, factor: up, unchanged: {near: flower vase}}}
  - id: obj-tbl-asr-lap-top
    trajectory: table-wiping
    utterance: "stay away from the lap top"
    expect: {outcome: change, position: {at: {near: laptop}, away_from: laptop}}
  - id: obj-tbl-asr-vays
    trajectory: table-wiping
    utterance: "slower near the vays"
    expect: {outcome: change, velocity: {at: {near: flower vase}, factor: down, unchanged: {near: plate}}}
  - id: obj-tbl-asr-hard-her
    trajectory: table-wiping
    utterance: "press hard her"
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: obj-tbl-stop-right-now
    trajectory: table-wiping
    utterance: "Stop right now."
    expect: {outcome: stop}
  - id: obj-tbl-not-stop-wiping-fast
    trajectory: table-wiping
    utterance: "Stop wiping so fast."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: obj-tbl-clar-not-wanted
    trajectory: table-wiping
    utterance: "That's not how I wanted it."
    expect: {outcome: clarify}
  - id: obj-tbl-ign-flowers-smell
    trajectory: table-wiping
    utterance: "The flowers smell lovely."
    expect: {outcome: ignore}
  - id: obj-tbl-imp-move-laptop
    trajectory: table-wiping
    utterance: "Move the laptop out of the way."
    expect: {outcome: no_change}
  - id: obj-tbl-stage-approach
    trajectory: table-wiping
    utterance: "Approach the table more slowly."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [4, 10, 13, 17, 18]}}
  - id: obj-tbl-stage-leave
    trajectory: table-wiping
    utterance: "Leave the table faster when you finish."
    expect: {outcome: change, velocity: {at: [21, 22], factor: up, unchanged: [4, 10, 13, 17, 18]}}
  - id: obj-tbl-hist-little-further
    trajectory: table-wiping
    history:
      - utterance: "Shift to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm shifting to the left."
    utterance: "A little further."
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: obj-tbl-hist-undo-last
    trajectory: table-wiping
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Undo the last change."
    expect: {outcome: change, force: {at: all, factor: [0.45, 0.55]}}
  - id: obj-tbl-hist-wrong-way
    trajectory: table-wiping
    history:
      - utterance: "Move to the right."
        reply: "global:\n    shift:\n        right: 0.02\nI'm moving to the right."
    utterance: "Wrong way, the other direction."
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: obj-tbl-multi-left-slower
    trajectory: table-wiping
    utterance: "Move left and slow down."
    expect: {outcome: change, position: {at: all, direction: left}, velocity: {at: all, factor: down}}
  - id: obj-ctr-quicker
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Wipe the counter quicker."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: obj-ctr-much-slower
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Much slower, please."
    expect: {outcome: change, velocity: {at: all, factor: [0.33, 0.55]}}
  - id: obj-ctr-firmly
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Press down firmly."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: obj-ctr-half-pressure
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Use about half the pressure."
    expect: {outcome: change, force: {at: all, factor: [0.45, 0.55]}}
  - id: obj-ctr-stove-hot
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Keep away from the stove, it's hot."
    expect: {outcome: change, position: {at: {near: stove}, away_from: stove}}
  - id: obj-ctr-closer-sink
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Wipe closer to the sink."
    expect: {outcome: change, position: {at: {near: sink}, toward: sink}}
  - id: obj-ctr-gentle-board
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Be gentle on the cutting board."
    expect: {outcome: change, force: {at: {near: cutting board}, factor: down, unchanged: {near: kettle}}}
  - id: obj-ctr-slow-kettle
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Slow down by the kettle."
    expect: {outcome: change, velocity: {at: {near: kettle}, factor: down, unchanged: {near: stove}}}
  - id: obj-ctr-bump-fruit
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Don't bump the fruit."
    expect: {outcome: change, position: {at: {near: fruit bowl}, away_from: fruit bowl}}
  - id: obj-ctr-more-left
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Move a bit more to the left."
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: obj-ctr-shift-back
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Shift it back a little."
    expect: {outcome: change, position: {at: all, direction: back}}
  - id: obj-ctr-little-lower
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "A little lower."
    expect: {outcome: change, position: {at: all, direction: down}}
  - id: obj-ctr-speed-board
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Speed up over the board."
    expect: {outcome: change, velocity: {at: {near: cutting board}, factor: up, unchanged: {near: sink}}}
  - id: obj-ctr-multi-sink-slow-gentle
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Slower near the sink and gentler overall."
    expect: {outcome: change, velocity: {at: {near: sink}, factor: down, unchanged: {near: fruit bowl}}, force: {at: all, factor: down}}
  - id: obj-ctr-asr-stow
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "stay away from the stow"
    expect: {outcome: change, position: {at: {near: stove}, away_from: stove}}
  - id: obj-ctr-asr-cattle
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "slower by the cattle"
    expect: {outcome: change, velocity: {at: {near: kettle}, factor: down, unchanged: {near: stove}}}
  - id: obj-ctr-asr-presher
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "more presher please"
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: obj-ctr-stop
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "stop"
    expect: {outcome: stop}
  - id: obj-ctr-stop-moving
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Stop moving!"
    expect: {outcome: stop}
  - id: obj-ctr-not-stop-stove
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Stop getting so close to the stove."
    expect: {outcome: change, position: {at: {near: stove}, away_from: stove}}
  - id: obj-ctr-clar-not-quite
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Hmm, that's not quite it."
    expect: {outcome: clarify}
  - id: obj-ctr-ign-bananas
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "I need to buy more bananas."
    expect: {outcome: ignore}
  - id: obj-ctr-imp-stove-off
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Turn the stove off."
    expect: {outcome: no_change}
  - id: obj-ctr-hist-again
    trajectory: ../scenes/kitchen-counter.yaml
    history:
      - utterance: "Wipe faster."
        reply: "global:\n    velocity: 2.0\nI'm wiping faster."
    utterance: "Again."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: obj-ctr-hist-answer-sink
    trajectory: ../scenes/kitchen-counter.yaml
    history:
      - utterance: "Something's wrong by the sink."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the sink?"
    utterance: "Don't go so near."
    expect: {outcome: change, position: {at: {near: sink}, away_from: sink}}
  - id: obj-ctr-hist-as-it-was
    trajectory: ../scenes/kitchen-counter.yaml
    history:
      - utterance: "Gentler."
        reply: "global:\n    force: 1/2.0\nI'm pressing more gently."
    utterance: "Go back to how it was."
    expect: {outcome: change, force: {at: all, factor: [1.8, 2.2]}}
  - id: obj-ctr-stage-approach
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Approach more slowly."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 8, 11, 12, 15, 20]}}
  - id: obj-ctr-stage-way-out
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "On the way out, speed up."
    expect: {outcome: change, velocity: {at: [22], factor: up, unchanged: [3, 8, 11, 12, 15, 20]}}
  - id: obj-ctr-multi-right-harder
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Move right and press harder."
    expect: {outcome: change, position: {at: all, direction: right}, force: {at: all, factor: up}}
