# cases/heldout41: held-back set, never tune on it (see README.md)
cases:
- id: obj-lib-vel-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Could you speed up a bit? The bell's about to go.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-lib-vel-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Slower, you're missing bits of the desk.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-lib-vel-03
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Go three times as fast, it only needs a quick once-over.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.4, 3.0]
- id: obj-lib-vel-04
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Nice and steady past the barcode scanner, it's wobbly on its stand.
  expect:
    outcome: change
    velocity:
      at: {near: barcode scanner}
      factor: down
      unchanged: {near: pile of books}
- id: obj-lib-frc-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Use much less pressure, this desk scratches really easily.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-lib-frc-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Give the bit by the returns basket a proper hard scrub, someone spilt juice there.
  expect:
    outcome: change
    force:
      at: {near: returns basket}
      factor: up
      unchanged: {near: hand sanitiser}
- id: obj-lib-frc-03
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Ever so slightly softer, if you don't mind.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-lib-pos-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Get right in around the pencils, there's shavings all over.
  expect:
    outcome: change
    position:
      at: {near: pencil pot}
      toward: pencil pot
- id: obj-lib-pos-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Closer in to the keyboard, there are crumbs underneath it.
  expect:
    outcome: change
    position:
      at: {near: keyboard}
      toward: keyboard
- id: obj-lib-pos-03
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Give the date stamp a wide berth, the ink pad's open.
  expect:
    outcome: change
    position:
      at: {near: date stamp}
      away_from: date stamp
- id: obj-lib-pos-04
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Don't get so near the sanitiser, it's leaking.
  expect:
    outcome: change
    position:
      at: {near: hand sanitiser}
      away_from: hand sanitiser
- id: obj-lib-pos-05
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Move your strokes over to the left by a few centimetres.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-lib-pos-06
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Pull back a little towards me, you're reaching too far over.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-lib-stage-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: On your way back to the trolley you can whizz along.
  expect:
    outcome: change
    velocity:
      at: [23, 24, 25]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]
- id: obj-lib-stage-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Be slower coming in at the start, there are kids about.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]
- id: obj-lib-multi-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Slower and gentler, please, it's an old desk.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-lib-multi-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Speed up along the desk, but press harder at the date stamp.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: date stamp}
      factor: up
      unchanged: {near: pile of books}
- id: obj-lib-multi-03
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Go a little lighter, and keep clear of the returns basket.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
    position:
      at: {near: returns basket}
      away_from: returns basket
- id: obj-lib-hist-01
  trajectory: scenes/school-library-issue-desk.yaml
  history:
  - {utterance: Move a bit to the right., reply: "global:\n    shift:\n        right: 0.03\nI'm moving a little\
      \ to the right."}
  utterance: No, other direction, not that way.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-lib-hist-02
  trajectory: scenes/school-library-issue-desk.yaml
  history:
  - {utterance: 'Faster, please.', reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Ooh, too quick now, knock it back a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.95]
- id: obj-lib-hist-03
  trajectory: scenes/school-library-issue-desk.yaml
  history:
  - {utterance: Be gentler near the keyboard., reply: "keyboard:\n    force: 1/2.0\nI'll be gentler near the keyboard."}
  utterance: Can you go gentler still there?
  expect:
    outcome: change
    force:
      at: {near: keyboard}
      factor: down
      unchanged: {near: pile of books}
- id: obj-lib-hist-04
  trajectory: scenes/school-library-issue-desk.yaml
  history:
  - {utterance: The scanner bit doesn't look right., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change near the barcode scanner?"}
  utterance: Just go round it more slowly.
  expect:
    outcome: change
    velocity:
      at: {near: barcode scanner}
      factor: down
      unchanged: {near: pile of books}
- id: obj-lib-asr-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: wipe closer to the returns bass kit
  expect:
    outcome: change
    position:
      at: {near: returns basket}
      toward: returns basket
- id: obj-lib-asr-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: slow down near the bar code scammer
  expect:
    outcome: change
    velocity:
      at: {near: barcode scanner}
      factor: down
      unchanged: {near: pile of books}
- id: obj-lib-asr-03
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: can you go jen tell her please
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-lib-asr-04
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: not so close to the pencil pop
  expect:
    outcome: change
    position:
      at: {near: pencil pot}
      away_from: pencil pot
- id: obj-lib-stop-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Stop, there's somebody's phone under your cloth!
  expect: {outcome: stop}
- id: obj-lib-stop-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Stop wiping, I still need to use the scanner.
  expect: {outcome: stop}
- id: obj-lib-stop-03
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Stop bumping into the pile of books!
  expect:
    outcome: change
    position:
      at: {near: pile of books}
      away_from: pile of books
- id: obj-lib-clar-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Hmm, no, I don't think that's it, love.
  expect: {outcome: clarify}
- id: obj-lib-clar-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: That looks a bit odd around the keyboard.
  expect: {outcome: clarify}
- id: obj-lib-clar-03
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Can you do the desk another way?
  expect: {outcome: clarify}
- id: obj-lib-ign-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Year sevens are coming in after lunch for their reading session.
  expect: {outcome: ignore}
- id: obj-lib-ign-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Mrs Patel, did the new atlases ever turn up?
  expect: {outcome: ignore}
- id: obj-lib-imp-01
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Wipe round the photocopier as well.
  expect: {outcome: no_change}
- id: obj-lib-imp-02
  trajectory: scenes/school-library-issue-desk.yaml
  utterance: Slow down by the globe, it spins if you touch it.
  expect: {outcome: no_change}
