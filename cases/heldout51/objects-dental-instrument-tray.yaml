# cases/heldout51: held-back set, never tune on it (see README.md)
cases:
- id: obj-dnt-vel-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Slow right down, I want to watch what you're doing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-dnt-vel-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Could you bump the speed up by about twenty percent?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: obj-dnt-vel-03
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Just nip past the paper cup quickly, there's nothing to clean over there.
  expect:
    outcome: change
    velocity:
      at:
        near: paper cup
      factor: up
      unchanged: [3, 4, 5, 6, 7]
- id: obj-dnt-vel-04
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Go ever so slightly slower around the tweezers.
  expect:
    outcome: change
    velocity:
      at:
        near: tweezers
      factor: down
      unchanged: [8, 9, 10, 11, 12]
- id: obj-dnt-frc-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Put a bit more elbow grease into it, there's dried stuff stuck on.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 2.0]
- id: obj-dnt-frc-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Lighter on the pressure around the mouth mirror, please.
  expect:
    outcome: change
    force:
      at:
        near: mouth mirror
      factor: down
      unchanged: [3, 4, 8, 9, 10]
- id: obj-dnt-frc-03
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Halve the pressure on the tray for me, would you?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-dnt-pos-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Get in closer to the cotton rolls, there's a spot of blood just beside them.
  expect:
    outcome: change
    position:
      at:
        near: cotton rolls
      toward: cotton rolls
- id: obj-dnt-pos-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Give the drill a wide berth.
  expect:
    outcome: change
    position:
      at:
        near: dental drill
      away_from: dental drill
- id: obj-dnt-pos-03
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Bit further over to the right, please.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-dnt-pos-04
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Come back towards me a little, you're right at the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-dnt-pos-05
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Bring it down about a centimetre.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-dnt-pos-06
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Can you go nearer the suction thing?
  expect:
    outcome: change
    position:
      at:
        near: suction tip
      toward: suction tip
- id: obj-dnt-stage-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Once you're done and pulling away, you can go a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: [1.05, 2.0]
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11]
- id: obj-dnt-stage-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Come in more slowly at the beginning, it's a tight space in here.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11]
- id: obj-dnt-multi-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Faster, and push a fair bit harder too.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-dnt-multi-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Slow down near the suction tip and stay off the paper cup.
  expect:
    outcome: change
    velocity:
      at:
        near: suction tip
      factor: down
      unchanged: [5, 6, 7, 8, 9]
    position:
      at:
        near: paper cup
      away_from: paper cup
- id: obj-dnt-multi-03
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: A little slower overall, and go gentler by the cotton rolls.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force:
      at:
        near: cotton rolls
      factor: down
      unchanged: [3, 4, 5, 10, 11]
- id: obj-dnt-hist-01
  trajectory: scenes/dental-instrument-tray.yaml
  history:
  - utterance: Go gentler around the tweezers.
    reply: "tweezers:\n    force: 1/2.0\nI'll be gentler around the tweezers."
  utterance: No, sorry, I meant the mouth mirror.
  expect:
    outcome: change
    force:
      at:
        near: mouth mirror
      factor: down
- id: obj-dnt-hist-02
  trajectory: scenes/dental-instrument-tray.yaml
  history:
  - utterance: Slow down a touch.
    reply: "global:\n    velocity: 1/1.25\nI'm slowing down a touch."
  utterance: Do that once more for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: obj-dnt-hist-03
  trajectory: scenes/dental-instrument-tray.yaml
  history:
  - utterance: Keep away from the paper cup.
    reply: "paper cup:\n    attract: 1/2.0\nI'll keep away from the paper cup."
  utterance: Forget that, it's fine to go near it after all.
  expect:
    outcome: change
    position:
      at:
        closest: paper cup
        count: 1
      toward: paper cup
- id: obj-dnt-hist-04
  trajectory: scenes/dental-instrument-tray.yaml
  history:
  - utterance: Shift a little to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm shifting a little to the left."
  utterance: A smidge more that way.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-dnt-asr-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: slow down by the suction tape
  expect:
    outcome: change
    velocity:
      at:
        near: suction tip
      factor: down
      unchanged: [5, 6, 7, 8, 9]
- id: obj-dnt-asr-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: less pressure on the cotton roles
  expect:
    outcome: change
    force:
      at:
        near: cotton rolls
      factor: down
      unchanged: [3, 4, 5, 10, 11]
- id: obj-dnt-asr-03
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: can you go a tad fast or with the wiping
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 2.0]
- id: obj-dnt-asr-04
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: keep a way from the mouse mirror
  expect:
    outcome: change
    position:
      at:
        near: mouth mirror
      away_from: mouth mirror
- id: obj-dnt-stop-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Hold on, stop, I need to grab something off the tray.
  expect:
    outcome: stop
- id: obj-dnt-stop-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Okay robot, stop.
  expect:
    outcome: stop
- id: obj-dnt-stop-03
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Stop rushing round the tweezers.
  expect:
    outcome: change
    velocity:
      at:
        near: tweezers
      factor: down
      unchanged: [8, 9, 10, 11, 12]
- id: obj-dnt-clar-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: That's not quite right, is it?
  expect:
    outcome: clarify
- id: obj-dnt-clar-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Something's off near the suction tip.
  expect:
    outcome: clarify
- id: obj-dnt-clar-03
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Ugh, I don't like that one bit.
  expect:
    outcome: clarify
- id: obj-dnt-ign-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Mrs Patel's next, she's always early on a Tuesday.
  expect:
    outcome: ignore
- id: obj-dnt-ign-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Is it lunchtime yet? I'm starving.
  expect:
    outcome: no_change
- id: obj-dnt-imp-01
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Be gentler near the syringe.
  expect:
    outcome: no_change
- id: obj-dnt-imp-02
  trajectory: scenes/dental-instrument-tray.yaml
  utterance: Slow down when you get to the spittoon.
  expect:
    outcome: no_change
