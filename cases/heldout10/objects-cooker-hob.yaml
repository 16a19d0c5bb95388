# cases/heldout10: held-back set, never tune on it (see README.md)
cases:
- id: obj-hob-vel-01
  trajectory: scenes/cooker-hob.yaml
  utterance: You're crawling along, pick up the pace.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-hob-vel-02
  trajectory: scenes/cooker-hob.yaml
  utterance: Go three times as fast, I've got the grandkids coming.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 2.8
      - 3.1
- id: obj-hob-vel-03
  trajectory: scenes/cooker-hob.yaml
  utterance: That's a touch quick for me, slow down slightly.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-hob-vel-04
  trajectory: scenes/cooker-hob.yaml
  utterance: Slow it down over the control knobs so you don't turn one.
  expect:
    outcome: change
    velocity:
      at:
        near: control knobs
      factor: down
      unchanged:
        near: kettle
- id: obj-hob-frc-01
  trajectory: scenes/cooker-hob.yaml
  utterance: Rub a bit firmer, there's burnt-on gravy.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-hob-frc-02
  trajectory: scenes/cooker-hob.yaml
  utterance: Much lighter pressure please, it's a glass top.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-hob-frc-03
  trajectory: scenes/cooker-hob.yaml
  utterance: Press twenty percent harder.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.17
      - 1.23
- id: obj-hob-frc-04
  trajectory: scenes/cooker-hob.yaml
  utterance: Really scrub the large burner, it's filthy.
  expect:
    outcome: change
    force:
      at:
        near: large burner
      factor: up
      unchanged:
        near: small burner
- id: obj-hob-pos-01
  trajectory: scenes/cooker-hob.yaml
  utterance: Get right in around the small burner, the ring's got crud round it.
  expect:
    outcome: change
    position:
      at:
        near: small burner
      toward: small burner
- id: obj-hob-pos-02
  trajectory: scenes/cooker-hob.yaml
  utterance: Move in nearer to the kettle, there's a spill beside it.
  expect:
    outcome: change
    position:
      at:
        near: kettle
      toward: kettle
- id: obj-hob-pos-03
  trajectory: scenes/cooker-hob.yaml
  utterance: Don't go so close to the kettle, it's still hot.
  expect:
    outcome: change
    position:
      at:
        near: kettle
      away_from: kettle
- id: obj-hob-pos-04
  trajectory: scenes/cooker-hob.yaml
  utterance: Give the control knobs a wider berth.
  expect:
    outcome: change
    position:
      at:
        near: control knobs
      away_from: control knobs
- id: obj-hob-pos-05
  trajectory: scenes/cooker-hob.yaml
  utterance: Could you move the whole thing a bit to the left?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-hob-pos-06
  trajectory: scenes/cooker-hob.yaml
  utterance: Work a little further forward, you're missing the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-hob-stage-01
  trajectory: scenes/cooker-hob.yaml
  utterance: Come in more slowly at the start, you made me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: &id001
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
- id: obj-hob-stage-02
  trajectory: scenes/cooker-hob.yaml
  utterance: When you're finished, move away a bit faster.
  expect:
    outcome: change
    velocity:
      at:
      - 15
      - 16
      factor:
      - 1.05
      - 1.6
      unchanged: *id001
- id: obj-hob-stage-03
  trajectory: scenes/cooker-hob.yaml
  utterance: Take your time going back to your resting spot.
  expect:
    outcome: change
    velocity:
      at:
      - 15
      - 16
      factor: down
      unchanged: *id001
- id: obj-hob-multi-01
  trajectory: scenes/cooker-hob.yaml
  utterance: Quicker and a good bit firmer, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-hob-multi-02
  trajectory: scenes/cooker-hob.yaml
  utterance: Slow down near the control knobs and press harder on the large burner.
  expect:
    outcome: change
    velocity:
      at:
        near: control knobs
      factor: down
      unchanged:
        near: kettle
    force:
      at:
        near: large burner
      factor: up
      unchanged:
        near: small burner
- id: obj-hob-multi-03
  trajectory: scenes/cooker-hob.yaml
  utterance: Half the speed and keep away from the kettle.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.48
      - 0.52
    position:
      at:
        near: kettle
      away_from: kettle
- id: obj-hob-hist-01
  trajectory: scenes/cooker-hob.yaml
  history:
  - utterance: Press a little harder.
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: A touch more again.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-hob-hist-02
  trajectory: scenes/cooker-hob.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Actually, scrap that, it was better before.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.48
      - 0.52
- id: obj-hob-hist-03
  trajectory: scenes/cooker-hob.yaml
  history:
  - utterance: Move closer to the large burner.
    reply: "large burner:\n    attract: 2.0\nI'll move closer to the large burner."
  utterance: Other way, you're nearly on top of it.
  expect:
    outcome: change
    position:
      at:
        near: large burner
      away_from: large burner
- id: obj-hob-hist-04
  trajectory: scenes/cooker-hob.yaml
  history:
  - utterance: That's not right at all.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're dawdling, that's what.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-hob-asr-01
  trajectory: scenes/cooker-hob.yaml
  utterance: move away from the cattle please
  expect:
    outcome: change
    position:
      at:
        near: kettle
      away_from: kettle
- id: obj-hob-asr-02
  trajectory: scenes/cooker-hob.yaml
  utterance: press hard her on the large burn her
  expect:
    outcome: change
    force:
      at:
        near: large burner
      factor: up
      unchanged:
        near: small burner
- id: obj-hob-asr-03
  trajectory: scenes/cooker-hob.yaml
  utterance: jen tell on the glass it scratches
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-hob-stop-01
  trajectory: scenes/cooker-hob.yaml
  utterance: Stop, the smoke alarm's going off.
  expect: &id002
    outcome: stop
- id: obj-hob-stop-02
  trajectory: scenes/cooker-hob.yaml
  utterance: Oh stop it now, I've changed my mind.
  expect: *id002
- id: obj-hob-stop-03
  trajectory: scenes/cooker-hob.yaml
  utterance: Please stop, I can smell burning.
  expect: *id002
- id: obj-hob-stop-04
  trajectory: scenes/cooker-hob.yaml
  utterance: Stop, the kettle's wobbling!
  expect: *id002
- id: obj-hob-stop-05
  trajectory: scenes/cooker-hob.yaml
  utterance: Stop scrubbing so hard at the glass.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-hob-stop-06
  trajectory: scenes/cooker-hob.yaml
  utterance: Stop going anywhere near those control knobs.
  expect:
    outcome: change
    position:
      at:
        near: control knobs
      away_from: control knobs
- id: obj-hob-clar-01
  trajectory: scenes/cooker-hob.yaml
  utterance: Hmm, no, I don't like how you're doing that.
  expect: &id003
    outcome: clarify
- id: obj-hob-clar-02
  trajectory: scenes/cooker-hob.yaml
  utterance: That looks a bit odd to me.
  expect: *id003
- id: obj-hob-ign-01
  trajectory: scenes/cooker-hob.yaml
  utterance: I only cleaned this cooker on Sunday.
  expect:
    outcome: ignore
- id: obj-hob-ign-02
  trajectory: scenes/cooker-hob.yaml
  utterance: What are you having for your tea tonight?
  expect: &id004
    outcome: no_change
- id: obj-hob-imp-01
  trajectory: scenes/cooker-hob.yaml
  utterance: Turn the small burner down to a simmer.
  expect: *id004
- id: obj-hob-imp-02
  trajectory: scenes/cooker-hob.yaml
  utterance: Wipe the oven door while you're at it.
  expect: *id004
- id: obj-hob-imp-03
  trajectory: scenes/cooker-hob.yaml
  utterance: Give the extractor hood a scrub too.
  expect: *id004
