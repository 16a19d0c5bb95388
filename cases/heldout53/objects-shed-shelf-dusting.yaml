# cases/heldout53: held-back set, never tune on it (see README.md)
cases:
- id: obj-shd-vel-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: That's a snail's pace, get a move on.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-shd-vel-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Slow right down when you get to the secateurs, they're sharp.
  expect:
    outcome: change
    velocity:
      at:
        near: secateurs
      factor: down
      unchanged:
        near: watering can
- id: obj-shd-vel-03
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Go half the speed you're going now.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.48
      - 0.52
- id: obj-shd-vel-04
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: You could go a tiny bit quicker past the plant pots.
  expect:
    outcome: change
    velocity:
      at:
        near: plant pots
      factor: up
      unchanged:
        near: secateurs
- id: obj-shd-frc-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Lighter, please, it's only dust.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-shd-frc-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Give the seed trays a good firm rub, they're filthy.
  expect:
    outcome: change
    force:
      at:
        near: seed tray
      factor: up
      unchanged:
        near: watering can
- id: obj-shd-frc-03
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Push down a little harder, you're hardly touching the wood.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-shd-pos-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Get in closer round the watering can, there's a ring of muck where it stood.
  expect:
    outcome: change
    position:
      at:
        near: watering can
      toward: watering can
- id: obj-shd-pos-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Don't go so near the secateurs, you'll knock them off the shelf.
  expect:
    outcome: change
    position:
      at:
        near: secateurs
      away_from: secateurs
- id: obj-shd-pos-03
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Could you work a bit further forward, nearer the wall?
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-shd-pos-04
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Come a little more towards me, you're missing the front edge.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-shd-pos-05
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Shift it along to the left a bit.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-shd-pos-06
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Can you nudge over to the right a few centimetres?
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-shd-stage-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Don't hang about on the way over to the shelf.
  expect:
    outcome: change
    velocity:
      at:
      - 2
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
- id: obj-shd-stage-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Take it slower when you pull away at the end, I don't want dust flying everywhere.
  expect:
    outcome: change
    velocity:
      at:
      - 15
      factor: down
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
- id: obj-shd-multi-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Quicker and a bit firmer, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-shd-multi-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Softer around the paint tin, but speed up everywhere else.
  expect:
    outcome: change
    velocity:
      at:
      - 3
      - 4
      - 13
      - 14
      factor: up
    force:
      at:
        near: paint tin
      factor: down
      unchanged:
        near: secateurs
- id: obj-shd-multi-03
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Go slower near the plant pots and don't get so close to them, they topple over.
  expect:
    outcome: change
    velocity:
      at:
        near: plant pots
      factor: down
      unchanged:
        near: secateurs
    position:
      at:
        near: plant pots
      away_from: plant pots
- id: obj-shd-hist-01
  trajectory: scenes/shed-shelf-dusting.yaml
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Slower again, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-shd-hist-02
  trajectory: scenes/shed-shelf-dusting.yaml
  history:
  - utterance: Get closer to the plant pots.
    reply: "plant pots:\n    attract: 2.0\nI'm moving closer to the plant pots."
  utterance: Oops, the other way, that's too close now.
  expect:
    outcome: change
    position:
      at:
        near: plant pots
      away_from: plant pots
- id: obj-shd-hist-03
  trajectory: scenes/shed-shelf-dusting.yaml
  history:
  - utterance: Be gentler on the seed tray.
    reply: "seed tray:\n    force: 1/2.0\nI'll be gentler on the seed tray."
  utterance: Even softer, it's only plastic.
  expect:
    outcome: change
    force:
      at:
        near: seed tray
      factor: down
      unchanged:
        near: watering can
- id: obj-shd-hist-04
  trajectory: scenes/shed-shelf-dusting.yaml
  history:
  - utterance: That's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're going much too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-shd-asr-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: be gentle around the secret ears
  expect:
    outcome: change
    force:
      at:
        near: secateurs
      factor: down
      unchanged:
        near: watering can
- id: obj-shd-asr-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: go closer to the water in can
  expect:
    outcome: change
    position:
      at:
        near: watering can
      toward: watering can
- id: obj-shd-asr-03
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: slow down round the seat tray
  expect:
    outcome: change
    velocity:
      at:
        near: seed tray
      factor: down
      unchanged:
        near: watering can
- id: obj-shd-asr-04
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: can you go a bit fast or near the ball of twin
  expect:
    outcome: change
    velocity:
      at:
        near: ball of twine
      factor: up
      unchanged:
        near: watering can
- id: obj-shd-stop-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Stop, stop, there's a spider on the cloth!
  expect:
    outcome: stop
- id: obj-shd-stop-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Right, you can stop now, thanks.
  expect:
    outcome: stop
- id: obj-shd-stop-03
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Stop brushing so close to the twine, it keeps unravelling.
  expect:
    outcome: change
    position:
      at:
        near: ball of twine
      away_from: ball of twine
- id: obj-shd-clar-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Ugh, no, not like that.
  expect:
    outcome: clarify
- id: obj-shd-clar-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: That's not right by the watering can.
  expect:
    outcome: clarify
- id: obj-shd-clar-03
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Eh, I don't think that's right somehow.
  expect:
    outcome: clarify
- id: obj-shd-ign-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: I really must sort this shed out one of these weekends.
  expect:
    outcome: ignore
- id: obj-shd-ign-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Have you seen the size of the tomatoes this year?
  expect:
    outcome: no_change
- id: obj-shd-imp-01
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Go easy near the lawnmower.
  expect:
    outcome: no_change
- id: obj-shd-imp-02
  trajectory: scenes/shed-shelf-dusting.yaml
  utterance: Keep clear of the hose reel on the end.
  expect:
    outcome: no_change
