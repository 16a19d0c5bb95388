# bridge-hri heldout2: a held-back evaluation set (see README.md). Never tune on it.
# Format: shared/FORMATS.md section 2 (interpretation case file).
cases:
- id: obj-wb-vel-easy-does-it
  trajectory: scenes/whiteboard.yaml
  utterance: Easy does it, a bit slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: obj-wb-vel-crawling
  trajectory: scenes/whiteboard.yaml
  utterance: You're crawling! Much faster, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.6, 3.0]
- id: obj-wb-vel-one-and-a-half
  trajectory: scenes/whiteboard.yaml
  utterance: Go one and a half times as fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.45, 1.55]
- id: obj-wb-frc-marker
  trajectory: scenes/whiteboard.yaml
  utterance: Press harder, the marker isn't coming off.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-wb-frc-photo-wedding
  trajectory: scenes/whiteboard.yaml
  utterance: Be gentle around the photo, it's my wedding picture.
  expect:
    outcome: change
    force:
      at: {near: photo}
      factor: down
      unchanged: {near: sticky note}
- id: obj-wb-frc-third-less
  trajectory: scenes/whiteboard.yaml
  utterance: A third less pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.77]
- id: obj-wb-pos-sticky-note
  trajectory: scenes/whiteboard.yaml
  utterance: Don't wipe over my sticky note.
  expect:
    outcome: change
    position:
      at: {near: sticky note}
      away_from: sticky note
- id: obj-wb-pos-higher
  trajectory: scenes/whiteboard.yaml
  utterance: Wipe a bit higher up.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-wb-pos-left-few-cm
  trajectory: scenes/whiteboard.yaml
  utterance: Move over to the left a few centimetres.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-wb-pos-calendar-ink
  trajectory: scenes/whiteboard.yaml
  utterance: Get closer to the calendar, there's ink next to it.
  expect:
    outcome: change
    position:
      at: {near: calendar}
      toward: calendar
- id: obj-wb-stage-on-your-way
  trajectory: scenes/whiteboard.yaml
  utterance: On your way to the board, go faster.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
- id: obj-wb-stage-pull-back
  trajectory: scenes/whiteboard.yaml
  utterance: When you pull back from the board, slow down.
  expect:
    outcome: change
    velocity:
      at: [18]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
- id: obj-wb-multi-slower-firmer
  trajectory: scenes/whiteboard.yaml
  utterance: Slower and firmer.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: obj-wb-multi-tray-quicker
  trajectory: scenes/whiteboard.yaml
  utterance: Press less near the marker tray and go quicker overall.
  expect:
    outcome: change
    force:
      at: {near: marker tray}
      factor: down
      unchanged: {near: sticky note}
    velocity:
      at: all
      factor: up
- id: obj-wb-hist-bit-further
  trajectory: scenes/whiteboard.yaml
  history:
  - utterance: Go a little to the right.
    reply: "global:\n    shift:\n        right: 0.02\nI'm moving a little to the right."
  utterance: A bit further.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-wb-hist-other-way
  trajectory: scenes/whiteboard.yaml
  history:
  - utterance: Move up a bit.
    reply: "global:\n    shift:\n        up: 0.02\nI'm moving up a bit."
  utterance: No no, I meant the opposite way.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-wb-hist-put-back
  trajectory: scenes/whiteboard.yaml
  history:
  - utterance: Softer near the photo.
    reply: "photo:\n    force: 1/2.0\nI'm pressing more softly near the photo."
  utterance: Put it back the way it was.
  expect:
    outcome: change
    force:
      at: {near: photo}
      factor: [1.6, 2.1]
      unchanged: {near: sticky note}
  note: 'decay: x1/2 then x2 at 3.6 cm from the photo gives 1.88, the exact undo is 1.78'
- id: obj-wb-asr-bored
  trajectory: scenes/whiteboard.yaml
  utterance: press hard her on the bored
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-wb-asr-sticky-knot
  trajectory: scenes/whiteboard.yaml
  utterance: stay away from the sticky knot
  expect:
    outcome: change
    position:
      at: {near: sticky note}
      away_from: sticky note
- id: obj-wb-asr-mark-a-tray
  trajectory: scenes/whiteboard.yaml
  utterance: slow down by the mark a tray
  expect:
    outcome: change
    velocity:
      at: {near: marker tray}
      factor: down
      unchanged: {near: sticky note}
- id: obj-wb-stop-smudging
  trajectory: scenes/whiteboard.yaml
  utterance: Stop, you're smudging it!
  expect:
    outcome: stop
- id: obj-wb-stop-not-dawdling
  trajectory: scenes/whiteboard.yaml
  utterance: Stop dawdling.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-wb-clar-all-wrong
  trajectory: scenes/whiteboard.yaml
  utterance: No, no, that's all wrong.
  expect:
    outcome: clarify
- id: obj-wb-ign-granddaughter
  trajectory: scenes/whiteboard.yaml
  utterance: My granddaughter drew that picture.
  expect:
    outcome: ignore
- id: obj-wb-imp-buy-milk
  trajectory: scenes/whiteboard.yaml
  utterance: Can you write buy milk on it?
  expect:
    outcome: no_change
- id: obj-wb-imp-window
  trajectory: scenes/whiteboard.yaml
  utterance: Clean the window as well.
  expect:
    outcome: no_change
