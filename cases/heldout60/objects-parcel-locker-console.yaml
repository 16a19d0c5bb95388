# cases/heldout60: held-back set, never tune on it (see README.md)
cases:
- id: obj-plk-vel-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Could you go a touch quicker? I've got a van waiting outside.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-plk-vel-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Honestly, it's crawling along. Get a move on.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-plk-vel-03
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Slow right down when you go over the card reader, would you?
  expect:
    outcome: change
    velocity:
      at: {near: card reader}
      factor: down
      unchanged: [4, 5, 6, 12, 13]
- id: obj-plk-vel-04
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Can you do it at about half the speed you're doing it now?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-plk-frc-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: You can lean on it a little more, it's only plastic.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-plk-frc-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Careful, you're pressing on that screen far too hard, it'll crack.
  expect:
    outcome: change
    force:
      at: {near: touch screen}
      factor: down
      unchanged: [9, 10, 13, 14, 15, 16, 17, 18]
- id: obj-plk-frc-03
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Ease off the pressure overall, there's no real muck on it.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-plk-pos-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Get in a bit closer to the barcode scanner, there's gunk round the edge of it.
  expect:
    outcome: change
    position:
      at: {near: barcode scanner}
      toward: barcode scanner
- id: obj-plk-pos-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Keep well clear of the camera lens please, you'll only smear it.
  expect:
    outcome: change
    position:
      at: {near: camera}
      away_from: camera
- id: obj-plk-pos-03
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Shift over to the left a little, you're missing a strip.
  expect:
    outcome: change
    position:
      at: &id001 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      direction: left
- id: obj-plk-pos-04
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Go a bit higher up, the top edge hasn't had a wipe.
  expect:
    outcome: change
    position:
      at: *id001
      direction: up
- id: obj-plk-pos-05
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Could you come down an inch or so?
  expect:
    outcome: change
    position:
      at: *id001
      direction: down
- id: obj-plk-pos-06
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Nudge it over to the right a fraction.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-plk-stage-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: No need to dawdle once you've finished and you're pulling away.
  expect:
    outcome: change
    velocity:
      at: [19, 20]
      factor: up
      unchanged: &id002 [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
- id: obj-plk-stage-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: When you're first coming up to the panel, go a bit steadier.
  expect:
    outcome: change
    velocity:
      at: [2, 3]
      factor: down
      unchanged: *id002
- id: obj-plk-multi-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Slower and a bit softer all round, if you don't mind.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-plk-multi-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Speed up a bit, but don't go anywhere near the help button.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    position:
      at: {near: help button}
      away_from: help button
- id: obj-plk-multi-03
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Give the keypad a firmer rub and take your time over it.
  expect:
    outcome: change
    force:
      at: {near: keypad}
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 13, 14, 18]
    velocity:
      at: {near: keypad}
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 13, 14, 18]
- id: obj-plk-hist-01
  trajectory: scenes/parcel-locker-console.yaml
  history:
  - {utterance: 'Go a little slower, would you?', reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: Slower again, just a tad.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: obj-plk-hist-02
  trajectory: scenes/parcel-locker-console.yaml
  history:
  - {utterance: Be gentler around the touch screen., reply: "touch screen:\n    force: 1/2.0\nI'll be gentler around\
      \ the touch screen."}
  utterance: Hmm, scrap that last one, the screen was fine as it was.
  expect:
    outcome: change
    force:
      at: {near: touch screen}
      factor: up
      unchanged: [9, 10, 13, 14, 15, 16, 17, 18]
- id: obj-plk-hist-03
  trajectory: scenes/parcel-locker-console.yaml
  history:
  - {utterance: Move over to the left a bit., reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit\
      \ to the left."}
  utterance: Other way, love, not that way.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-plk-hist-04
  trajectory: scenes/parcel-locker-console.yaml
  history:
  - {utterance: Something's not right at the card reader., reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change at the card reader?"}
  utterance: Press less.
  expect:
    outcome: change
    force:
      at: {near: card reader}
      factor: down
      unchanged: [4, 5, 6, 7, 8, 11, 12, 13, 14, 15]
- id: obj-plk-asr-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: go slow around the bar code scammer
  expect:
    outcome: change
    velocity:
      at: {near: barcode scanner}
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 16, 17, 18]
- id: obj-plk-asr-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: press hard her on the key pad
  expect:
    outcome: change
    force:
      at: {near: keypad}
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 13, 14, 18]
- id: obj-plk-asr-03
  trajectory: scenes/parcel-locker-console.yaml
  utterance: keep a way from the touch cream
  expect:
    outcome: change
    position:
      at: {near: touch screen}
      away_from: touch screen
- id: obj-plk-asr-04
  trajectory: scenes/parcel-locker-console.yaml
  utterance: can you go a bit quick or by the receipts lot
  expect:
    outcome: change
    velocity:
      at: {near: receipt slot}
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 16, 17, 18]
- id: obj-plk-stop-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Stop! There's someone trying to use it.
  expect: {outcome: stop}
- id: obj-plk-stop-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Okay, stop now please, that'll do for today.
  expect: {outcome: stop}
- id: obj-plk-stop-03
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Stop pushing so hard on it, you'll rub the lettering off.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-plk-clar-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Hmm, I'm not keen on how you're doing that.
  expect: {outcome: clarify}
- id: obj-plk-clar-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: That's not what I had in mind for the help button.
  expect: {outcome: clarify}
- id: obj-plk-clar-03
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Oh, that's all wrong, that is.
  expect: {outcome: clarify}
- id: obj-plk-ign-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: My neighbour's parcel went missing from one of these last week.
  expect: {outcome: ignore}
- id: obj-plk-ign-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Is this the one that takes returns as well, Dave?
  expect: {outcome: ignore}
- id: obj-plk-imp-01
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Go gently round the coin slot.
  expect: {outcome: no_change}
- id: obj-plk-imp-02
  trajectory: scenes/parcel-locker-console.yaml
  utterance: Take it slower by the fingerprint pad, it's fiddly.
  expect: {outcome: no_change}
