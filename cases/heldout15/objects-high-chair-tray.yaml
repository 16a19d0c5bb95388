# cases/heldout15: held-back set, never tune on it (see README.md)
cases:
- id: obj-hch-vel-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Quick as you can, she's getting fussy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-hch-vel-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: Bit slower, you're making her jump.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-hch-vel-03
  trajectory: scenes/high-chair-tray.yaml
  utterance: Go three times slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.31
      - 0.36
- id: obj-hch-vel-04
  trajectory: scenes/high-chair-tray.yaml
  utterance: Can you go twenty percent faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
- id: obj-hch-vel-05
  trajectory: scenes/high-chair-tray.yaml
  utterance: Slow down near the sippy cup.
  expect:
    outcome: change
    velocity:
      at:
        near: sippy cup
      factor: down
      unchanged:
        near: cereal bowl
- id: obj-hch-vel-06
  trajectory: scenes/high-chair-tray.yaml
  utterance: You can go a lot quicker round the teething ring.
  expect:
    outcome: change
    velocity:
      at:
        near: teething ring
      factor:
      - 1.6
      - 3.0
      unchanged:
        near: cereal bowl
- id: obj-hch-frc-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Press harder, the porridge has dried on.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-hch-frc-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: Not so rough, it's only a plastic tray.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-hch-frc-03
  trajectory: scenes/high-chair-tray.yaml
  utterance: Much firmer around the cereal bowl, it's caked on there.
  expect:
    outcome: change
    force:
      at:
        near: cereal bowl
      factor:
      - 1.6
      - 3.0
      unchanged:
        near: sippy cup
- id: obj-hch-frc-04
  trajectory: scenes/high-chair-tray.yaml
  utterance: Go softer near her cup.
  expect:
    outcome: change
    force:
      at:
        near: sippy cup
      factor: down
      unchanged:
        near: cereal bowl
- id: obj-hch-pos-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Get right in by the spoon, there's yoghurt there.
  expect:
    outcome: change
    position:
      at:
        near: plastic spoon
      toward: plastic spoon
- id: obj-hch-pos-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: Mind the bowl, don't tip it over.
  expect:
    outcome: change
    position:
      at:
        near: cereal bowl
      away_from: cereal bowl
- id: obj-hch-pos-03
  trajectory: scenes/high-chair-tray.yaml
  utterance: Further back towards me a bit.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-hch-pos-04
  trajectory: scenes/high-chair-tray.yaml
  utterance: Move over to the left slightly.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-hch-pos-05
  trajectory: scenes/high-chair-tray.yaml
  utterance: Not so close to the teether.
  expect:
    outcome: change
    position:
      at:
        near: teething ring
      away_from: teething ring
- id: obj-hch-pos-06
  trajectory: scenes/high-chair-tray.yaml
  utterance: A little higher, you're catching the lip of the tray.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-hch-stage-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Slow down as you come towards the tray, she gets scared.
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
      - 15
      - 16
      - 17
- id: obj-hch-stage-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: When you're pulling away from the tray you can put your foot down.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged: *id001
- id: obj-hch-multi-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Faster and a bit gentler.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-hch-multi-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: Slow down and give it a bit more welly.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: obj-hch-multi-03
  trajectory: scenes/high-chair-tray.yaml
  utterance: Stay away from the sippy cup and scrub harder.
  expect:
    outcome: change
    position:
      at:
        near: sippy cup
      away_from: sippy cup
    force:
      at: all
      factor: up
- id: obj-hch-multi-04
  trajectory: scenes/high-chair-tray.yaml
  utterance: Gentler by the bowl, but quicker overall.
  expect:
    outcome: change
    force:
      at:
        near: cereal bowl
      factor: down
      unchanged:
        near: sippy cup
    velocity:
      at: all
      factor: up
- id: obj-hch-hist-01
  trajectory: scenes/high-chair-tray.yaml
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Slow it down a smidge more, she's still jumpy.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-hch-hist-02
  trajectory: scenes/high-chair-tray.yaml
  history:
  - utterance: Press harder by the cereal bowl.
    reply: "cereal bowl:\n    force: 2.0\nI'll press harder by the cereal bowl."
  utterance: Too much, take it back a bit.
  expect:
    outcome: change
    force:
      at:
        near: cereal bowl
      factor: down
      unchanged:
        near: sippy cup
- id: obj-hch-hist-03
  trajectory: scenes/high-chair-tray.yaml
  history:
  - utterance: Get closer to the spoon.
    reply: "plastic spoon:\n    attract: 2.0\nI'll get closer to the spoon."
  utterance: No no, other way round, love.
  expect:
    outcome: change
    position:
      at:
        near: plastic spoon
      away_from: plastic spoon
- id: obj-hch-hist-04
  trajectory: scenes/high-chair-tray.yaml
  history:
  - utterance: That's wrong.
    reply: "global:\n    clarification: true\nWhat should I change?"
  utterance: Less pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-hch-hist-05
  trajectory: scenes/high-chair-tray.yaml
  history:
  - utterance: Faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Forget that, go back to normal speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.47
      - 0.53
- id: obj-hch-asr-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Slow down by the serial bowl.
  expect:
    outcome: change
    velocity:
      at:
        near: cereal bowl
      factor: down
      unchanged:
        near: sippy cup
- id: obj-hch-asr-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: Softer by the sip he cup.
  expect:
    outcome: change
    force:
      at:
        near: sippy cup
      factor: down
      unchanged:
        near: cereal bowl
- id: obj-hch-asr-03
  trajectory: scenes/high-chair-tray.yaml
  utterance: Keep a way from the teeth in ring.
  expect:
    outcome: change
    position:
      at:
        near: teething ring
      away_from: teething ring
- id: obj-hch-asr-04
  trajectory: scenes/high-chair-tray.yaml
  utterance: Fast her please, she's wriggling.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-hch-asr-05
  trajectory: scenes/high-chair-tray.yaml
  utterance: Press hard are on the tray.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-hch-stop-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Stop! She's grabbing at you.
  expect:
    outcome: stop
- id: obj-hch-stop-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: Please stop, she needs changing.
  expect:
    outcome: stop
- id: obj-hch-stop-03
  trajectory: scenes/high-chair-tray.yaml
  utterance: Stop going so slow, it's taking forever.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-hch-stop-04
  trajectory: scenes/high-chair-tray.yaml
  utterance: Stop scrubbing it so hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-hch-stop-05
  trajectory: scenes/high-chair-tray.yaml
  utterance: Don't stop, she loves watching you.
  expect:
    outcome: no_change
- id: obj-hch-clar-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Um, that's not what I meant at all.
  expect:
    outcome: clarify
- id: obj-hch-clar-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: I'm not happy with how it's doing round the cup.
  expect:
    outcome: clarify
- id: obj-hch-ign-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Who's a messy girl then?
  expect:
    outcome: ignore
- id: obj-hch-ign-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: She's teething again, poor thing.
  expect:
    outcome: ignore
- id: obj-hch-imp-01
  trajectory: scenes/high-chair-tray.yaml
  utterance: Wipe her face too while you're there.
  expect:
    outcome: no_change
- id: obj-hch-imp-02
  trajectory: scenes/high-chair-tray.yaml
  utterance: Fold the tray away when you're done.
  expect:
    outcome: no_change
- id: obj-hch-imp-03
  trajectory: scenes/high-chair-tray.yaml
  utterance: Be careful near the bib.
  expect:
    outcome: no_change
