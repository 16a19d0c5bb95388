# cases/heldout65: held-back set, never tune on it (see README.md)
cases:
- id: obj-bak-vel-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: Slow down, love, you'll have the cake stand off.
  expect:
    outcome: change
    velocity:
      at:
        near: cake stand
      factor: down
- id: obj-bak-vel-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: About thirty percent quicker would be grand, we open in ten minutes.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.35]
- id: obj-bak-vel-03
  trajectory: scenes/bakery-display-case.yaml
  utterance: You're crawling past the napkin holder, speed up there.
  expect:
    outcome: change
    velocity:
      at:
        near: napkin holder
      factor: up
      unchanged:
        near: biscuit jar
- id: obj-bak-vel-04
  trajectory: scenes/bakery-display-case.yaml
  utterance: Way too fast for glass, that. Slow it right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-bak-frc-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: Firmer, there's smears all over this glass.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-bak-frc-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: Much lighter near the card reader, the screen cracks if you look at it.
  expect:
    outcome: change
    force:
      at:
        near: card machine
      factor: down
      unchanged:
        near: cake stand
- id: obj-bak-frc-03
  trajectory: scenes/bakery-display-case.yaml
  utterance: Just a smidge more pressure, if you can.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-bak-pos-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: Get right in by the tip jar, there's icing sugar all round it.
  expect:
    outcome: change
    position:
      at:
        near: tip jar
      toward: tip jar
- id: obj-bak-pos-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: Don't go so close to the cake stand, the dome's only resting on it.
  expect:
    outcome: change
    position:
      at:
        near: cake stand
      away_from: cake stand
- id: obj-bak-pos-03
  trajectory: scenes/bakery-display-case.yaml
  utterance: Move across to the right a bit, you're leaving a streak.
  expect:
    outcome: change
    position:
      at: &id001 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
      direction: right
- id: obj-bak-pos-04
  trajectory: scenes/bakery-display-case.yaml
  utterance: Come back towards me a touch, you're only doing the far half.
  expect:
    outcome: change
    position:
      at: *id001
      direction: back
- id: obj-bak-pos-05
  trajectory: scenes/bakery-display-case.yaml
  utterance: Keep well away from them biscuit jars.
  expect:
    outcome: change
    position:
      at:
        near: biscuit jar
      away_from: biscuit jar
- id: obj-bak-pos-06
  trajectory: scenes/bakery-display-case.yaml
  utterance: Reach out further away from me, the customer side is still grubby.
  expect:
    outcome: change
    position:
      at: *id001
      direction: forward
- id: obj-bak-stage-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: Ease up a bit on the speed while you're coming down onto the glass.
  expect:
    outcome: change
    velocity:
      at: [3]
      factor: [0.6, 0.95]
      unchanged: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]
- id: obj-bak-stage-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: When you lift off at the end, get out of the way sharpish.
  expect:
    outcome: change
    velocity:
      at: [24]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]
- id: obj-bak-multi-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: A bit closer to the napkins, and go slower while you're there.
  expect:
    outcome: change
    position:
      at:
        near: napkin holder
      toward: napkin holder
    velocity:
      at:
        near: napkin holder
      factor: down
      unchanged:
        near: biscuit jar
- id: obj-bak-multi-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: Quicker, and lean on it a bit more, this counter's filthy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-bak-multi-03
  trajectory: scenes/bakery-display-case.yaml
  utterance: Slower near the card machine and keep off the tip jar.
  expect:
    outcome: change
    velocity:
      at:
        near: card machine
      factor: down
      unchanged:
        near: cake stand
    position:
      at:
        near: tip jar
      away_from: tip jar
- id: obj-bak-hist-01
  trajectory: scenes/bakery-display-case.yaml
  history:
  - utterance: Slower, please.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
  utterance: Hmm, now that's too slow, somewhere in between.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.1, 1.8]
- id: obj-bak-hist-02
  trajectory: scenes/bakery-display-case.yaml
  history:
  - utterance: Press harder near the tip jar.
    reply: "tip jar:\n    force: 2.0\nI'm pressing harder at the tip jar."
  utterance: Scrap that, it was fine before.
  expect:
    outcome: change
    force:
      at:
        near: tip jar
      factor: down
      unchanged:
        near: cake stand
- id: obj-bak-hist-03
  trajectory: scenes/bakery-display-case.yaml
  history:
  - utterance: Could you be careful there?
    reply: "global:\n    clarification: true\nWhat would you like me to be careful about?"
  utterance: The card machine. Give it more room.
  expect:
    outcome: change
    position:
      at:
        near: card machine
      away_from: card machine
- id: obj-bak-hist-04
  trajectory: scenes/bakery-display-case.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
  utterance: Another couple of centimetres that way, if you can.
  expect:
    outcome: change
    position:
      at: *id001
      direction: left
- id: obj-bak-asr-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: be more jen tell by the cake stand
  expect:
    outcome: change
    force:
      at:
        near: cake stand
      factor: down
      unchanged:
        near: tip jar
- id: obj-bak-asr-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: slow down near the tip jaw
  expect:
    outcome: change
    velocity:
      at:
        near: tip jar
      factor: down
      unchanged:
        near: cake stand
- id: obj-bak-asr-03
  trajectory: scenes/bakery-display-case.yaml
  utterance: closer to the napkin hold her
  expect:
    outcome: change
    position:
      at:
        near: napkin holder
      toward: napkin holder
- id: obj-bak-asr-04
  trajectory: scenes/bakery-display-case.yaml
  utterance: go quick her along the glass
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-bak-stop-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: Stop, stop, there's a customer reaching in!
  expect:
    outcome: stop
- id: obj-bak-stop-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: Can you stop please, I need to get the croissants in.
  expect:
    outcome: stop
- id: obj-bak-stop-03
  trajectory: scenes/bakery-display-case.yaml
  utterance: Stop dawdling by the card machine.
  expect:
    outcome: change
    velocity:
      at:
        near: card machine
      factor: up
      unchanged:
        near: cake stand
- id: obj-bak-clar-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: Ooh, hang on, I'm not sure I like that.
  expect:
    outcome: clarify
- id: obj-bak-clar-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: Careful with the jar.
  expect:
    outcome: clarify
- id: obj-bak-clar-03
  trajectory: scenes/bakery-display-case.yaml
  utterance: That's not what I meant by giving it a wipe.
  expect:
    outcome: clarify
- id: obj-bak-ign-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: Two sourdoughs and a dozen rolls for the Patels at eleven.
  expect:
    outcome: ignore
- id: obj-bak-ign-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: Ooh, the smell of those cinnamon buns.
  expect:
    outcome: ignore
- id: obj-bak-imp-01
  trajectory: scenes/bakery-display-case.yaml
  utterance: Give the bread slicer a wipe as well.
  expect:
    outcome: no_change
- id: obj-bak-imp-02
  trajectory: scenes/bakery-display-case.yaml
  utterance: Slow right down near the coffee machine.
  expect:
    outcome: no_change
