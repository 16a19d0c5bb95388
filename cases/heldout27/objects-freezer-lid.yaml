# cases/heldout27: held-back set, never tune on it (see README.md)
cases:
- id: obj-frz-vel-01
  trajectory: scenes/freezer-lid.yaml
  utterance: You can speed up a bit, it's only a bit of dust on there.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-frz-vel-02
  trajectory: scenes/freezer-lid.yaml
  utterance: Goodness, that's painfully slow. Could you get a move on?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-frz-vel-03
  trajectory: scenes/freezer-lid.yaml
  utterance: Take it much slower round the torch, I don't want it rolling off.
  expect:
    outcome: change
    velocity:
      at:
        near: torch
      factor: down
      unchanged:
        near: washing powder box
- id: obj-frz-vel-04
  trajectory: scenes/freezer-lid.yaml
  utterance: Nip past the laundry basket a little quicker, would you?
  expect:
    outcome: change
    velocity:
      at:
        near: laundry basket
      factor: up
      unchanged:
        near: lid handle
- id: obj-frz-frc-01
  trajectory: scenes/freezer-lid.yaml
  utterance: Put some elbow grease into it, there's sticky rings all over this lid.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-frz-frc-02
  trajectory: scenes/freezer-lid.yaml
  utterance: Ooh, not so heavy-handed, love, you'll dent the lid.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-frz-frc-03
  trajectory: scenes/freezer-lid.yaml
  utterance: Press a touch harder where the washing powder box is, there's powder caked on.
  expect:
    outcome: change
    force:
      at:
        near: washing powder box
      factor: up
      unchanged:
        near: torch
- id: obj-frz-frc-04
  trajectory: scenes/freezer-lid.yaml
  utterance: Go gently by the tea towels, please.
  expect:
    outcome: change
    force:
      at:
        near: tea towels
      factor: down
      unchanged:
        near: laundry basket
- id: obj-frz-pos-01
  trajectory: scenes/freezer-lid.yaml
  utterance: Get right in next to the handle, that's where all the fingerprints are.
  expect:
    outcome: change
    position:
      at:
        near: lid handle
      toward: lid handle
- id: obj-frz-pos-02
  trajectory: scenes/freezer-lid.yaml
  utterance: Could you keep clear of the laundry basket? It's full of clean washing.
  expect:
    outcome: change
    position:
      at:
        near: laundry basket
      away_from: laundry basket
- id: obj-frz-pos-03
  trajectory: scenes/freezer-lid.yaml
  utterance: You're giving that torch a wide berth, you can go nearer to it.
  expect:
    outcome: change
    position:
      at:
        near: torch
      toward: torch
- id: obj-frz-pos-04
  trajectory: scenes/freezer-lid.yaml
  utterance: Mind the washing powder, if you get too close you'll knock it over.
  expect:
    outcome: change
    position:
      at:
        near: washing powder box
      away_from: washing powder box
- id: obj-frz-dir-01
  trajectory: scenes/freezer-lid.yaml
  utterance: Can you shuffle over a little to the left?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-frz-dir-02
  trajectory: scenes/freezer-lid.yaml
  utterance: Reach a bit further forward, you're not getting the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-frz-dir-03
  trajectory: scenes/freezer-lid.yaml
  utterance: Come over to the right an inch or so.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-frz-stage-01
  trajectory: scenes/freezer-lid.yaml
  utterance: When you're finished and lifting off, you can go quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 24
      - 25
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
      - 16
      - 17
      - 18
      - 19
      - 20
      - 21
      - 22
      - 23
- id: obj-frz-stage-02
  trajectory: scenes/freezer-lid.yaml
  utterance: Come down onto the lid more slowly at the start, you made me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
      - 16
      - 17
      - 18
      - 19
      - 20
      - 21
      - 22
      - 23
      - 24
      - 25
- id: obj-frz-multi-01
  trajectory: scenes/freezer-lid.yaml
  utterance: Slow down and press a bit firmer, you're just skating over the top.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-frz-multi-02
  trajectory: scenes/freezer-lid.yaml
  utterance: Quicker overall, but be careful round the torch, lighter there.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: torch
      factor: down
      unchanged:
        near: washing powder box
- id: obj-frz-multi-03
  trajectory: scenes/freezer-lid.yaml
  utterance: Scoot a little to the left and ease off on the speed.
  expect:
    outcome: change
    position:
      at: all
      direction: left
    velocity:
      at: all
      factor: down
- id: obj-frz-hist-01
  trajectory: scenes/freezer-lid.yaml
  history:
  - utterance: Go a bit slower near the lid handle.
    reply: "lid handle:\n    velocity: 1/1.5\nI'm slowing down a little near the handle."
  utterance: Slower still round there, if you don't mind.
  expect:
    outcome: change
    velocity:
      at:
        near: lid handle
      factor: down
      unchanged:
        near: laundry basket
- id: obj-frz-hist-02
  trajectory: scenes/freezer-lid.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
  utterance: Oh, that's far too much, can you go back to how you had it?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.56
- id: obj-frz-hist-03
  trajectory: scenes/freezer-lid.yaml
  history:
  - utterance: It's not right near the towels.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the tea towels?"
  utterance: You're too close, they keep getting snagged.
  expect:
    outcome: change
    position:
      at:
        near: tea towels
      away_from: tea towels
- id: obj-frz-hist-04
  trajectory: scenes/freezer-lid.yaml
  history:
  - utterance: Speed up by the torch.
    reply: "torch:\n    velocity: 2.0\nI'm speeding up near the torch."
  utterance: Sorry, I meant by the washing powder, not the torch.
  expect:
    outcome: change
    velocity:
      at:
        near: washing powder box
      factor: up
      unchanged:
      - 1
      - 2
      - 3
      - 4
      - 5
      - 24
      - 25
- id: obj-frz-asr-01
  trajectory: scenes/freezer-lid.yaml
  utterance: you can go fast or than this
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-frz-asr-02
  trajectory: scenes/freezer-lid.yaml
  utterance: be more jen tell round the torque
  expect:
    outcome: change
    force:
      at:
        near: torch
      factor: down
      unchanged:
        near: washing powder box
- id: obj-frz-asr-03
  trajectory: scenes/freezer-lid.yaml
  utterance: stay away from the washing pow the box
  expect:
    outcome: change
    position:
      at:
        near: washing powder box
      away_from: washing powder box
- id: obj-frz-asr-04
  trajectory: scenes/freezer-lid.yaml
  utterance: press hard are near the tee tower is
  expect:
    outcome: change
    force:
      at:
        near: tea towels
      factor: up
      unchanged:
        near: laundry basket
- id: obj-frz-stop-01
  trajectory: scenes/freezer-lid.yaml
  utterance: Stop, stop, there's a cable caught under you!
  expect:
    outcome: stop
- id: obj-frz-stop-02
  trajectory: scenes/freezer-lid.yaml
  utterance: Right, that's enough for today, please stop.
  expect:
    outcome: stop
- id: obj-frz-stop-03
  trajectory: scenes/freezer-lid.yaml
  utterance: Stop dawdling, it's only a freezer.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-frz-clar-01
  trajectory: scenes/freezer-lid.yaml
  utterance: Hmm, I'm not so sure about that.
  expect:
    outcome: clarify
- id: obj-frz-clar-02
  trajectory: scenes/freezer-lid.yaml
  utterance: That isn't quite what I had in mind round the handle.
  expect:
    outcome: clarify
- id: obj-frz-ign-01
  trajectory: scenes/freezer-lid.yaml
  utterance: I really must defrost this thing before Christmas.
  expect:
    outcome: ignore
- id: obj-frz-ign-02
  trajectory: scenes/freezer-lid.yaml
  utterance: Oh, there's the tumble dryer beeping, I'll sort that out in a minute.
  expect:
    outcome: ignore
- id: obj-frz-imp-01
  trajectory: scenes/freezer-lid.yaml
  utterance: Give the tumble dryer door a wipe while you're at it.
  expect:
    outcome: no_change
