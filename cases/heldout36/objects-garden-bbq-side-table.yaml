# cases/heldout36: held-back set, never tune on it (see README.md)
cases:
- id: obj-bbq-vel-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Slow it down a touch, will you?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-bbq-vel-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Nip along a bit quicker past the candle.
  expect:
    outcome: change
    velocity:
      at:
        near: citronella candle
      factor: up
      unchanged:
        near: chopping board
- id: obj-bbq-vel-03
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Go a good deal faster, we've got guests coming at six.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: obj-bbq-vel-04
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Could you take it at half the speed?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: obj-bbq-frc-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Really put some elbow grease into it, there's burnt fat everywhere.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: obj-bbq-frc-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Gently by the beer bottle, it's a full one.
  expect:
    outcome: change
    force:
      at:
        near: beer bottle
      factor: down
      unchanged:
        near: chopping board
- id: obj-bbq-frc-03
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Not so hard, you'll scratch the finish.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-bbq-pos-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: There's sauce by the ketchup, get right up close to it.
  expect:
    outcome: change
    position:
      at:
        near: ketchup bottle
      toward: ketchup bottle
- id: obj-bbq-pos-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Nearer the chopping board, please.
  expect:
    outcome: change
    position:
      at:
        near: chopping board
      toward: chopping board
- id: obj-bbq-pos-03
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Give the tongs a wider berth, they'll end up on the patio.
  expect:
    outcome: change
    position:
      at:
        near: tongs
      away_from: tongs
- id: obj-bbq-pos-04
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Move a fraction to the right.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-bbq-pos-05
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Reach a little further forward, you're missing the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-bbq-pos-06
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Lift up slightly, you're dragging on the rim.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-bbq-stage-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: When you finish and pull away, slow down, the hose is behind you.
  expect:
    outcome: change
    velocity:
      at:
      - 19
      - 20
      factor: down
      unchanged: &id001
      - 5
      - 7
      - 9
      - 11
      - 15
      - 17
- id: obj-bbq-stage-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: You can be quicker getting over to the table at the beginning.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      - 3
      factor: up
      unchanged: *id001
- id: obj-bbq-multi-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Faster and firmer.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-bbq-multi-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Gentler on the chopping board and slow down at the pepper grinder.
  expect:
    outcome: change
    force:
      at:
        near: chopping board
      factor: down
      unchanged:
        near: beer bottle
    velocity:
      at:
        near: pepper grinder
      factor: down
      unchanged:
        near: tongs
- id: obj-bbq-multi-03
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Slow down and keep away from the candle, it's lit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at:
        near: citronella candle
      away_from: citronella candle
- id: obj-bbq-hist-01
  trajectory: scenes/garden-bbq-side-table.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Go on, a little bit more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-bbq-hist-02
  trajectory: scenes/garden-bbq-side-table.yaml
  history:
  - utterance: Press harder near the tongs.
    reply: "tongs:\n    force: 2.0\nI'm pressing harder near the tongs."
  utterance: Other way, that's far too much.
  expect:
    outcome: change
    force:
      at:
        near: tongs
      factor: down
      unchanged:
        near: pepper grinder
- id: obj-bbq-hist-03
  trajectory: scenes/garden-bbq-side-table.yaml
  history:
  - utterance: That's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're too close to the pepper.
  expect:
    outcome: change
    position:
      at:
        near: pepper grinder
      away_from: pepper grinder
- id: obj-bbq-hist-04
  trajectory: scenes/garden-bbq-side-table.yaml
  history:
  - utterance: Slow down by the ketchup bottle.
    reply: "ketchup bottle:\n    velocity: 1/2.0\nI'm slowing down by the ketchup bottle."
  utterance: Actually, scrap that last one, it was fine before.
  expect:
    outcome: change
    velocity:
      at:
        near: ketchup bottle
      factor: up
      unchanged:
        near: citronella candle
- id: obj-bbq-asr-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: go gentle her on the chopping bored
  expect:
    outcome: change
    force:
      at:
        near: chopping board
      factor: down
      unchanged:
        near: beer bottle
- id: obj-bbq-asr-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: faster past the cat sup bottle
  expect:
    outcome: change
    velocity:
      at:
        near: ketchup bottle
      factor: up
      unchanged:
        near: beer bottle
- id: obj-bbq-asr-03
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: closer to the pepper grind her
  expect:
    outcome: change
    position:
      at:
        near: pepper grinder
      toward: pepper grinder
- id: obj-bbq-asr-04
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: press harder it's still grease he
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-bbq-stop-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Whoa, stop, the tongs are going over!
  expect: &id002
    outcome: stop
- id: obj-bbq-stop-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Please stop, the wasps are back.
  expect: *id002
- id: obj-bbq-stop-03
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Stop dawdling around the tongs.
  expect:
    outcome: change
    velocity:
      at:
        near: tongs
      factor: up
      unchanged:
        near: pepper grinder
- id: obj-bbq-clar-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Nah, that's not how I'd do it.
  expect: &id003
    outcome: clarify
- id: obj-bbq-clar-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: I'm not happy with what you're doing near the beer bottle.
  expect: *id003
- id: obj-bbq-clar-03
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Eh, that looks a bit odd to me.
  expect: *id003
- id: obj-bbq-ign-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Burgers or sausages tonight, what do you reckon?
  expect: &id004
    outcome: no_change
- id: obj-bbq-ign-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: The roses are looking lovely this year.
  expect:
    outcome: ignore
- id: obj-bbq-imp-01
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Slow down near the fish slice.
  expect: *id004
- id: obj-bbq-imp-02
  trajectory: scenes/garden-bbq-side-table.yaml
  utterance: Give the gas bottle a good wipe as well.
  expect: *id004
