# dev2: object scenes: table-wiping, bookshelf, kitchen-counter (turned frame: left = -y).

cases:
  - id: obj-tbl2-lighter-mug
    trajectory: table-wiping
    utterance: "Lighter around the mug."
    expect: {"outcome": "change", "force": {"at": {"near": "coffee mug"}, "factor": "down", "unchanged": {"near": "laptop"}}}
  - id: obj-tbl2-slow-computer
    trajectory: table-wiping
    utterance: "Please slow down by the computer."
    expect: {"outcome": "change", "velocity": {"at": {"near": "laptop"}, "factor": "down", "unchanged": {"near": "coffee mug"}}}
  - id: obj-tbl2-clear-flowers
    trajectory: table-wiping
    utterance: "Steer clear of the flowers."
    expect: {"outcome": "change", "position": {"at": {"near": "flower vase"}, "away_from": "flower vase"}}
  - id: obj-tbl2-closer-plate
    trajectory: table-wiping
    utterance: "Get a little closer to the plate."
    expect: {"outcome": "change", "position": {"at": {"near": "plate"}, "toward": "plate"}}
  - id: obj-tbl2-lot-left
    trajectory: table-wiping
    utterance: "Shift a lot to the left."
    expect: {"outcome": "change", "position": {"at": "all", "direction": "left"}}
  - id: obj-tbl2-forward-touch
    trajectory: table-wiping
    utterance: "Go forward a touch."
    expect: {"outcome": "change", "position": {"at": "all", "direction": "forward"}}
  - id: obj-tbl2-stage-way-in
    trajectory: table-wiping
    utterance: "Go slower on the way in."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": "down", "unchanged": [4, 10, 13, 17, 18]}}
  - id: obj-tbl2-stage-lift-end
    trajectory: table-wiping
    utterance: "Lift off faster at the end."
    expect: {"outcome": "change", "velocity": {"at": [21, 22], "factor": "up", "unchanged": [4, 10, 13, 17, 18]}}
  - id: obj-tbl2-asr-lap-top
    trajectory: table-wiping
    utterance: "gentler near the lap top"
    expect: {"outcome": "change", "force": {"at": {"near": "laptop"}, "factor": "down", "unchanged": {"near": "coffee mug"}}}
  - id: obj-tbl2-asr-vace
    trajectory: table-wiping
    utterance: "avoid the vace"
    expect: {"outcome": "change", "position": {"at": {"near": "flower vase"}, "away_from": "flower vase"}}
  - id: obj-tbl2-multi-harder-faster
    trajectory: table-wiping
    utterance: "Press harder and go faster."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "up"}, "velocity": {"at": "all", "factor": "up"}}
  - id: obj-tbl2-hist-bit-less
    trajectory: table-wiping
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'll press harder."
    utterance: "A bit less than that."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: obj-tbl2-ign-old-table
    trajectory: table-wiping
    utterance: "This table is really old."
    expect: {"outcome": "ignore"}
  - id: obj-tbl2-clar-off-plate
    trajectory: table-wiping
    utterance: "Something's off near the plate."
    expect: {"outcome": "clarify"}
  - id: obj-tbl2-stop-freeze-please
    trajectory: table-wiping
    utterance: "Freeze, please."
    expect: {"outcome": "stop"}
  - id: obj-tbl2-firmly-wipe
    trajectory: table-wiping
    utterance: "Could you wipe more firmly?"
    expect: {"outcome": "change", "force": {"at": "all", "factor": "up"}}
  - id: obj-shf2-gentle-clock
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Be careful and gentle near the clock."
    expect: {"outcome": "change", "force": {"at": {"near": "clock"}, "factor": "down", "unchanged": {"near": "books"}}}
  - id: obj-shf2-away-plant
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Keep away from the potted plant."
    expect: {"outcome": "change", "position": {"at": {"near": "potted plant"}, "away_from": "potted plant"}}
  - id: obj-shf2-books-faster
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Dust faster around the books."
    expect: {"outcome": "change", "velocity": {"at": {"near": "books"}, "factor": "up", "unchanged": {"near": "clock"}}}
  - id: obj-shf2-down-little
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Move down a little."
    expect: {"outcome": "change", "position": {"at": "all", "direction": "down"}}
  - id: obj-shf2-tiny-right
    trajectory: ../scenes/bookshelf.yaml
    utterance: "A tiny bit more to the right."
    expect: {"outcome": "change", "position": {"at": "all", "direction": "right"}}
  - id: obj-shf2-stage-leave-shelf
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Slower when you leave the shelf."
    expect: {"outcome": "change", "velocity": {"at": [16, 17], "factor": "down", "unchanged": [4, 7, 11, 14]}}
  - id: obj-shf2-asr-clok
    trajectory: ../scenes/bookshelf.yaml
    utterance: "softer by the clok"
    expect: {"outcome": "change", "force": {"at": {"near": "clock"}, "factor": "down", "unchanged": {"near": "books"}}}
  - id: obj-shf2-multi-photo
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Near the photo, slower and more gently."
    expect: {"outcome": "change", "velocity": {"at": {"near": "photo frame"}, "factor": "down", "unchanged": {"near": "clock"}}, "force": {"at": {"near": "photo frame"}, "factor": "down", "unchanged": {"near": "clock"}}}
  - id: obj-shf2-hist-opposite-dir
    trajectory: ../scenes/bookshelf.yaml
    history:
      - utterance: "Shift left."
        reply: "global:\n    shift:\n        left: 0.02\nI'll shift left."
    utterance: "No, the opposite direction."
    expect: {"outcome": "change", "position": {"at": "all", "direction": "right"}}
  - id: obj-ctr2-stove-harder
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Scrub harder by the stove."
    expect: {"outcome": "change", "force": {"at": {"near": "stove"}, "factor": "up", "unchanged": {"near": "sink"}}}
  - id: obj-ctr2-sink-slower
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Go slower around the sink."
    expect: {"outcome": "change", "velocity": {"at": {"near": "sink"}, "factor": "down", "unchanged": {"near": "stove"}}}
  - id: obj-ctr2-clear-kettle
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Stay clear of the kettle."
    expect: {"outcome": "change", "position": {"at": {"near": "kettle"}, "away_from": "kettle"}}
  - id: obj-ctr2-scoot-left
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Scoot over to the left a bit."
    expect: {"outcome": "change", "position": {"at": "all", "direction": "left"}}
  - id: obj-ctr2-move-back-bit
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Move it back a bit."
    expect: {"outcome": "change", "position": {"at": "all", "direction": "back"}}
  - id: obj-ctr2-asr-bored
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "slow down by the cutting bored"
    expect: {"outcome": "change", "velocity": {"at": {"near": "cutting board"}, "factor": "down", "unchanged": {"near": "sink"}}}
  - id: obj-ctr2-asr-kettel
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "keep away from the kettel"
    expect: {"outcome": "change", "position": {"at": {"near": "kettle"}, "away_from": "kettle"}}
  - id: obj-ctr2-asr-sinc
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "gentler near the sinc"
    expect: {"outcome": "change", "force": {"at": {"near": "sink"}, "factor": "down", "unchanged": {"near": "stove"}}}
  - id: obj-ctr2-stage-approach
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Take the approach slowly."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": "down", "unchanged": [3, 8, 11, 12, 15, 20]}}
  - id: obj-ctr2-multi-fruit
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Near the fruit bowl, lighter and slower."
    expect: {"outcome": "change", "force": {"at": {"near": "fruit bowl"}, "factor": "down", "unchanged": {"near": "sink"}}, "velocity": {"at": {"near": "fruit bowl"}, "factor": "down", "unchanged": {"near": "sink"}}}
  - id: obj-ctr2-clar-not-happy
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "I'm not happy with how you do the sink."
    expect: {"outcome": "clarify"}
  - id: obj-ctr2-ign-pasta
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "I made pasta on that stove last night."
    expect: {"outcome": "ignore"}
  - id: obj-ctr2-stop-now
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "Stop right there, now stop!"
    expect: {"outcome": "stop"}
  - id: obj-ctr2-press-firmer-polite
    trajectory: ../scenes/kitchen-counter.yaml
    utterance: "If you could press a little firmer that would be great."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.05, 1.6]}}
