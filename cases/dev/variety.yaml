# Dev cases, mixed scenes: graded words and numbers, body-part groups (hand, forearm, arm),
# continuing and partial undo, more stops / not-stops, complaints, small talk and object wording.
cases:
  - id: vel-bath-tiny-bit-faster
    trajectory: bathing
    utterance: "A tiny bit faster."
    expect: {outcome: change, velocity: {at: all, factor: [1.02, 1.4]}}
  - id: vel-scr-really-slow
    trajectory: scratching
    utterance: "Really slow down."
    expect: {outcome: change, velocity: {at: all, factor: [0.33, 0.6]}}
  - id: vel-feed-very-fast
    trajectory: feeding
    utterance: "Go very fast."
    expect: {outcome: change, velocity: {at: all, factor: [1.8, 3.0]}}
  - id: vel-feed-two-times
    trajectory: feeding
    utterance: "Two times faster."
    expect: {outcome: change, velocity: {at: all, factor: [1.9, 2.1]}}
  - id: vel-scr-by-half
    trajectory: scratching
    utterance: "Slow down by half."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - id: vel-bath-arm-slower
    trajectory: bathing
    utterance: "Slower on my arm."
    expect: {outcome: change, velocity: {at: [3, 4, 7, 8, 11, 12, 15, 16], factor: down}}
  - id: frc-bath-twenty-percent-more
    trajectory: bathing
    utterance: "20 percent more pressure."
    expect: {outcome: change, force: {at: all, factor: [1.15, 1.25]}}
  - id: frc-scr-tiny-bit-less
    trajectory: scratching
    utterance: "A tiny bit less pressure."
    expect: {outcome: change, force: {at: all, factor: [0.7, 0.98]}}
  - id: frc-bath-really-gently
    trajectory: bathing
    utterance: "Really gently, please."
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.6]}}
  - id: frc-bath-hand-softer
    trajectory: bathing
    utterance: "Softer on my hand."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: frc-bath-forearm-harder
    trajectory: bathing
    utterance: "Harder on my forearm."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: pos-feed-distance-face
    trajectory: feeding
    utterance: "Keep your distance from my face."
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: hist-scr-keep-going
    trajectory: scratching
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Keep going."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: hist-bath-even-slower
    trajectory: bathing
    history:
      - utterance: "Slower, please."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
    utterance: "Even slower."
    expect: {outcome: change, velocity: {at: all, factor: [0.33, 0.9]}}
  - id: hist-feed-go-back-little
    trajectory: feeding
    history:
      - utterance: "Much faster."
        reply: "global:\n    velocity: 2.5\nI'm going much faster."
    utterance: "Go back a little."
    expect: {outcome: change, velocity: {at: all, factor: [0.5, 0.95]}}
  - id: hist-tbl-forget-that
    trajectory: table-wiping
    history:
      - utterance: "Press harder on the table."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Forget that."
    expect: {outcome: change, force: {at: all, factor: [0.45, 0.55]}}
  - id: hist-shf-wrong-direction
    trajectory: ../scenes/bookshelf.yaml
    history:
      - utterance: "Shift left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm shifting left."
    utterance: "Wrong direction."
    expect: {outcome: change, position: {at: all, direction: right}}
  - id: hist-bath-answer-elbow-slower
    trajectory: bathing
    history:
      - utterance: "My elbow hurts a bit."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
    utterance: "Go slower there, please."
    expect: {outcome: change, velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
  - id: stop-feed-hey-stop
    trajectory: feeding
    utterance: "Hey, stop!"
    expect: {outcome: stop}
  - id: stop-tbl-now-robot
    trajectory: table-wiping
    utterance: "Robot, stop now."
    expect: {outcome: stop}
  - id: stop-scr-not-doing-fast
    trajectory: scratching
    utterance: "Stop doing that so fast."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: stop-bath-not-touching-wrist
    trajectory: bathing
    utterance: "Stop touching my wrist."
    expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}
  - id: clar-bath-hurts
    trajectory: bathing
    utterance: "Ouch, that hurts."
    expect: {outcome: clarify}
  - id: clar-scr-not-sure-like
    trajectory: scratching
    utterance: "I'm not sure I like this."
    expect: {outcome: clarify}
  - id: ign-feed-nurse-soon
    trajectory: feeding
    utterance: "The nurse will be here soon."
    expect: {outcome: ignore}
  - id: ign-bath-thank-you
    trajectory: bathing
    utterance: "Thank you."
    expect: {outcome: no_change}
  - id: imp-scr-nose
    trajectory: scratching
    utterance: "Scratch my nose."
    expect: {outcome: no_change}
  - id: imp-tbl-chair
    trajectory: table-wiping
    utterance: "Wipe the chair."
    expect: {outcome: no_change}
  - id: obj-tbl-around-plate
    trajectory: table-wiping
    utterance: "Go around the plate."
    expect: {outcome: change, position: {at: {near: plate}, away_from: plate}}
  - id: obj-shf-closer-photo
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Closer to the photo."
    expect: {outcome: change, position: {at: {near: photo frame}, toward: photo frame}}
  - id: obj-tbl-lighter-vase
    trajectory: table-wiping
    utterance: "Lighter near the vase."
    expect: {outcome: change, force: {at: {near: flower vase}, factor: down, unchanged: {near: plate}}}
  - id: obj-tbl-higher
    trajectory: table-wiping
    utterance: "Higher."
    expect: {outcome: change, position: {at: all, direction: up}}
  - id: obj-shf-lower-bit
    trajectory: ../scenes/bookshelf.yaml
    utterance: "Lower down a bit."
    expect: {outcome: change, position: {at: all, direction: down}}
  - id: obj-tbl-right-lot
    trajectory: table-wiping
    utterance: "Move right a lot."
    expect: {outcome: change, position: {at: all, direction: right}}
  - id: obj-shf-forward-slower
    trajectory: ../scenes/bookshelf.yaml
    utterance: "A bit forward and slower."
    expect: {outcome: change, position: {at: all, direction: forward}, velocity: {at: all, factor: down}}
  - id: asr-bath-jently
    trajectory: bathing
    utterance: "jently please"
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: asr-bath-rest
    trajectory: bathing
    utterance: "softer on my rest"
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: asr-feed-boll
    trajectory: feeding
    utterance: "slow near the boll"
    expect: {outcome: change, velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}}
  - id: asr-bath-el-bo
    trajectory: bathing
    utterance: "more gentle on the el bo"
    expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
