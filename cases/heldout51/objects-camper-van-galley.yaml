# cases/heldout51: held-back set, never tune on it (see README.md)
cases:
- id: obj-van-vel-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: Could you speed up a bit? We haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 2.0]
- id: obj-van-vel-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: Take it nice and slow round the kettle, it's only just boiled.
  expect:
    outcome: change
    velocity:
      at:
        near: kettle
      factor: down
      unchanged: [9, 10, 11, 12, 13, 14]
- id: obj-van-vel-03
  trajectory: scenes/camper-van-galley.yaml
  utterance: You're going about twice as fast as I'd like.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.56]
- id: obj-van-vel-04
  trajectory: scenes/camper-van-galley.yaml
  utterance: No need to crawl along like that, you can go a good deal quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-van-frc-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: Give it a proper scrub, this worktop's filthy after the weekend.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-van-frc-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: Ease off the pressure near the storage jars, they're only cheap glass.
  expect:
    outcome: change
    force:
      at:
        near: storage jars
      factor: down
      unchanged: [10, 11, 12, 13, 14]
- id: obj-van-frc-03
  trajectory: scenes/camper-van-galley.yaml
  utterance: Use about a third less pressure, please.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: obj-van-pos-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: Get right in close to the chopping board, the crumbs always collect along its edge.
  expect:
    outcome: change
    position:
      at:
        near: chopping board
      toward: chopping board
- id: obj-van-pos-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: Don't get too near the kettle, I don't want it knocked off.
  expect:
    outcome: change
    position:
      at:
        near: kettle
      away_from: kettle
- id: obj-van-pos-03
  trajectory: scenes/camper-van-galley.yaml
  utterance: Budge over a touch to the left, there's a sticky patch you keep missing.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-van-pos-04
  trajectory: scenes/camper-van-galley.yaml
  utterance: Reach a little further forward, you keep missing the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-van-pos-05
  trajectory: scenes/camper-van-galley.yaml
  utterance: Lift the cloth up slightly, you're catching the bottoms of things.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-van-pos-06
  trajectory: scenes/camper-van-galley.yaml
  utterance: Keep the cloth clear of the pots, would you.
  expect:
    outcome: change
    position:
      at:
        near: salt and pepper pots
      away_from: salt and pepper pots
- id: obj-van-stage-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: When you've finished and you're heading back, you can get a move on.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-van-stage-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: Slow down while you're coming in to start, you made me jump just then.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-van-multi-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: Slower and a little gentler, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-van-multi-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: Scrub harder by the sink but keep well away from the washing-up bottle.
  expect:
    outcome: change
    force:
      at:
        near: sink
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9]
    position:
      at:
        near: washing-up bottle
      away_from: washing-up bottle
- id: obj-van-multi-03
  trajectory: scenes/camper-van-galley.yaml
  utterance: You can speed up, just go softer on the pressure round the kettle.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: kettle
      factor: down
      unchanged: [8, 9, 10, 11, 12, 13, 14]
- id: obj-van-hist-01
  trajectory: scenes/camper-van-galley.yaml
  history:
  - utterance: Bit quicker, please.
    reply: "global:\n    velocity: 1.5\nI'm going a bit quicker."
  utterance: Ooh, go on, a bit more than that even.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-van-hist-02
  trajectory: scenes/camper-van-galley.yaml
  history:
  - utterance: Press harder on it.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Actually, put it back how it was, that's too much.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.6]
- id: obj-van-hist-03
  trajectory: scenes/camper-van-galley.yaml
  history:
  - utterance: Move over to the right a little.
    reply: "global:\n    shift:\n        right: 0.02\nI'm moving a little to the right."
  utterance: No, wrong way, over the other side I meant.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-van-hist-04
  trajectory: scenes/camper-van-galley.yaml
  history:
  - utterance: That bit by the sink isn't right.
    reply: "global:\n    clarification: true\nWhat would you like me to change by the sink?"
  utterance: You're pressing too hard round there, the enamel's worn thin.
  expect:
    outcome: change
    force:
      at:
        near: sink
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9]
- id: obj-van-asr-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: slow down by the cattle please
  expect:
    outcome: change
    velocity:
      at:
        near: kettle
      factor: down
      unchanged: [9, 10, 11, 12, 13, 14]
- id: obj-van-asr-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: be jen tell around the chopping bored
  expect:
    outcome: change
    force:
      at:
        near: chopping board
      factor: down
      unchanged: [3, 4, 5, 12, 13, 14]
- id: obj-van-asr-03
  trajectory: scenes/camper-van-galley.yaml
  utterance: press hard her near the sync
  expect:
    outcome: change
    force:
      at:
        near: sink
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9]
- id: obj-van-asr-04
  trajectory: scenes/camper-van-galley.yaml
  utterance: stay away from the washing a bottle
  expect:
    outcome: change
    position:
      at:
        near: washing-up bottle
      away_from: washing-up bottle
- id: obj-van-stop-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: Stop, stop, the kettle's going over!
  expect:
    outcome: stop
- id: obj-van-stop-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: Right, that'll do for the worktop, please stop now.
  expect:
    outcome: stop
- id: obj-van-stop-03
  trajectory: scenes/camper-van-galley.yaml
  utterance: Stop scrubbing so hard, you'll take the finish off.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-van-clar-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: Hmm, no, that's not what I had in mind.
  expect:
    outcome: clarify
- id: obj-van-clar-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: I'm not happy with how you're doing round the chopping board.
  expect:
    outcome: clarify
- id: obj-van-clar-03
  trajectory: scenes/camper-van-galley.yaml
  utterance: That doesn't look right to me at all.
  expect:
    outcome: clarify
- id: obj-van-ign-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: We're parked up at Loch Lomond tonight, lovely spot.
  expect:
    outcome: ignore
- id: obj-van-ign-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: Did you remember to turn the gas off, Dave?
  expect:
    outcome: no_change
- id: obj-van-imp-01
  trajectory: scenes/camper-van-galley.yaml
  utterance: Be extra gentle around the toaster.
  expect:
    outcome: no_change
- id: obj-van-imp-02
  trajectory: scenes/camper-van-galley.yaml
  utterance: Go slower past the fruit bowl.
  expect:
    outcome: no_change
