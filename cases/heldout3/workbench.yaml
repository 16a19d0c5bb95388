# cases/heldout3: held-back set, never tune on it (see README.md)
cases:
- id: obj-wb-faster
  trajectory: scenes/workbench.yaml
  utterance: Sand faster, we haven't got all day.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-wb-slower-little
  trajectory: scenes/workbench.yaml
  utterance: A wee bit slower on the board.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-wb-harder
  trajectory: scenes/workbench.yaml
  utterance: Lean on it harder.
  expect:
    outcome: change
    force:
      at: &id001 [3, 4, 5, 6, 7, 8]
      factor: up
- id: obj-wb-softer-vise
  trajectory: scenes/workbench.yaml
  utterance: Go lighter near the vise, the board flexes there.
  expect:
    outcome: change
    force:
      at: {near: vise}
      factor: down
      unchanged: {near: paint tin}
- id: obj-wb-slow-tin
  trajectory: scenes/workbench.yaml
  utterance: Slow down passing the paint tin so you don't knock it.
  expect:
    outcome: change
    velocity:
      at: {near: paint tin}
      factor: down
      unchanged: {near: vise}
- id: obj-wb-away-tin
  trajectory: scenes/workbench.yaml
  utterance: Stay clear of the paint tin.
  expect:
    outcome: change
    position:
      at: {near: paint tin}
      away_from: paint tin
- id: obj-wb-away-toolbox
  trajectory: scenes/workbench.yaml
  utterance: You're brushing the toolbox, move away from it.
  expect:
    outcome: change
    position:
      at: {near: toolbox}
      away_from: toolbox
- id: obj-wb-closer-vise
  trajectory: scenes/workbench.yaml
  utterance: Get right up close to the vise, that end's still rough.
  expect:
    outcome: change
    position:
      at: {near: vise}
      toward: vise
- id: obj-wb-shift-left
  trajectory: scenes/workbench.yaml
  utterance: Move the whole path a centimetre to the left.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-wb-shift-back
  trajectory: scenes/workbench.yaml
  utterance: Bring it back toward me by two centimetres.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-wb-stop
  trajectory: scenes/workbench.yaml
  utterance: Stop the sander!
  expect: {outcome: stop}
- id: obj-wb-stop-wait
  trajectory: scenes/workbench.yaml
  utterance: Wait, stop, there's a nail.
  expect: {outcome: stop}
- id: obj-wb-clar
  trajectory: scenes/workbench.yaml
  utterance: That doesn't look right to me.
  expect: {outcome: clarify}
- id: obj-wb-ign
  trajectory: scenes/workbench.yaml
  utterance: My father built this bench in 1962.
  expect: {outcome: ignore}
- id: obj-wb-imp
  trajectory: scenes/workbench.yaml
  utterance: Switch to a finer grit.
  expect: {outcome: no_change}
- id: obj-wb-hist-less
  trajectory: scenes/workbench.yaml
  history:
  - {utterance: 'Harder, please.', reply: "global:\n    force: 1.5\nI'm pressing harder."}
  utterance: Bit less than that.
  expect:
    outcome: change
    force:
      at: *id001
      factor: [0.5, 0.95]
- id: obj-wb-hist-undo
  trajectory: scenes/workbench.yaml
  history:
  - {utterance: Slow by the tin., reply: "paint tin:\n    velocity: 1/2.0\nI'll slow down by the paint tin."}
  utterance: Scrap that last change.
  expect:
    outcome: change
    velocity:
      at: {near: paint tin}
      factor: up
      unchanged: {near: vise}
- id: obj-wb-multi
  trajectory: scenes/workbench.yaml
  utterance: Faster, and ease off the pressure by the toolbox.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: toolbox}
      factor: down
      unchanged: {near: vise}
- id: obj-wb-asr
  trajectory: scenes/workbench.yaml
  utterance: Mover way from the tool box.
  expect:
    outcome: change
    position:
      at: {near: toolbox}
      away_from: toolbox
- id: obj-wb-retreat
  trajectory: scenes/workbench.yaml
  utterance: When you lift off at the end, go slower.
  expect:
    outcome: change
    velocity:
      at: [9, 10]
      factor: down
      unchanged: [3, 5, 6, 7]
- id: obj-wb-not-stop
  trajectory: scenes/workbench.yaml
  utterance: Stop bearing down so much near the vise.
  expect:
    outcome: change
    force:
      at: {near: vise}
      factor: down
      unchanged: {near: paint tin}
- id: obj-wb-answer
  trajectory: scenes/workbench.yaml
  history:
  - {utterance: 'Hmm, not great.', reply: "global:\n    clarification: true\nWhat isn't great about it?"}
  utterance: Too heavy-handed.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
