# cases/heldout6: held-back set, never tune on it (see README.md)
cases:
- id: obj-van-vel-01
  trajectory: scenes/vanity.yaml
  utterance: Could you speed it up a bit? We haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id005
      - 1.05
      - 1.6
- id: obj-van-vel-02
  trajectory: scenes/vanity.yaml
  utterance: Oh, that's awfully slow, love, go a lot quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id001
      - 1.8
      - 3.0
- id: obj-van-vel-03
  trajectory: scenes/vanity.yaml
  utterance: Slow down round the soap dish, it'll end up in the sink.
  expect:
    outcome: change
    velocity:
      at:
        near: soap dish
      factor: down
      unchanged:
        near: toothbrush mug
- id: obj-van-vel-04
  trajectory: scenes/vanity.yaml
  utterance: Take your time near the tap, would you.
  expect:
    outcome: change
    velocity:
      at:
        near: tap
      factor: down
      unchanged:
        near: soap dish
- id: obj-van-vel-05
  trajectory: scenes/vanity.yaml
  utterance: Go about thirty percent slower overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.66
      - 0.74
- id: obj-van-vel-06
  trajectory: scenes/vanity.yaml
  utterance: You can zip along by the hand cream, there's nothing there to knock over.
  expect:
    outcome: change
    velocity:
      at:
        near: hand cream
      factor: up
      unchanged:
        near: tap
- id: obj-van-frc-01
  trajectory: scenes/vanity.yaml
  utterance: Scrub harder round the tap, there's limescale all over it.
  expect:
    outcome: change
    force:
      at:
        near: tap
      factor: up
      unchanged:
        near: soap dish
- id: obj-van-frc-02
  trajectory: scenes/vanity.yaml
  utterance: Not so heavy-handed, you'll scratch the finish.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-van-frc-03
  trajectory: scenes/vanity.yaml
  utterance: Ease off the pressure a touch near the toothbrush mug.
  expect:
    outcome: change
    force:
      at:
        near: toothbrush mug
      factor:
      - 0.6
      - 0.95
      unchanged:
        near: soap dish
- id: obj-van-frc-04
  trajectory: scenes/vanity.yaml
  utterance: Give it a proper scrub all over, double the pressure.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.9
      - 2.1
- id: obj-van-frc-05
  trajectory: scenes/vanity.yaml
  utterance: Really lean on it by the soap dish, that gunk is caked on.
  expect:
    outcome: change
    force:
      at:
        closest: soap dish
        count: 1
      factor: *id001
      unchanged:
        near: toothbrush mug
- id: obj-van-pos-01
  trajectory: scenes/vanity.yaml
  utterance: Get a bit closer to the tap, you're missing the grime round the base.
  expect:
    outcome: change
    position:
      at:
        near: tap
      toward: tap
- id: obj-van-pos-02
  trajectory: scenes/vanity.yaml
  utterance: Keep away from the toothbrush mug, please, I don't want it knocked over.
  expect:
    outcome: change
    position:
      at:
        near: toothbrush mug
      away_from: toothbrush mug
- id: obj-van-pos-03
  trajectory: scenes/vanity.yaml
  utterance: Don't go so near the hand cream.
  expect:
    outcome: change
    position:
      at:
        near: hand cream
      away_from: hand cream
- id: obj-van-pos-04
  trajectory: scenes/vanity.yaml
  utterance: Shift it all a little to the left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-van-pos-05
  trajectory: scenes/vanity.yaml
  utterance: Could you work a bit further back towards me? You're right up against the mirror.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-van-pos-06
  trajectory: scenes/vanity.yaml
  utterance: Move over to the right a touch, the mess is on that side.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-van-stage-01
  trajectory: scenes/vanity.yaml
  utterance: Slow down on the way in, you make me jump.
  expect:
    outcome: change
    velocity:
      at: &id004
      - 1
      - 2
      factor: down
      unchanged: &id002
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
- id: obj-van-stage-02
  trajectory: scenes/vanity.yaml
  utterance: Once you're done you can head off a lot quicker.
  expect:
    outcome: change
    velocity:
      at: &id003
      - 17
      - 18
      factor:
      - 1.8
      - 3.0
      unchanged: *id002
- id: obj-van-stage-03
  trajectory: scenes/vanity.yaml
  utterance: Pull away more slowly when you've finished, there's the towel rail behind you.
  expect:
    outcome: change
    velocity:
      at: *id003
      factor: down
      unchanged: *id002
- id: obj-van-stage-04
  trajectory: scenes/vanity.yaml
  utterance: Be quicker getting over to the sink at the start.
  expect:
    outcome: change
    velocity:
      at: *id004
      factor: up
      unchanged: *id002
- id: obj-van-multi-01
  trajectory: scenes/vanity.yaml
  utterance: Slower and gentler round the soap dish, please.
  expect:
    outcome: change
    velocity:
      at:
        near: soap dish
      factor: down
      unchanged:
        near: toothbrush mug
    force:
      at:
        near: soap dish
      factor: down
      unchanged:
        near: toothbrush mug
- id: obj-van-multi-02
  trajectory: scenes/vanity.yaml
  utterance: Go faster overall, but press less by the tap.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: tap
      factor: down
      unchanged:
        near: soap dish
- id: obj-van-multi-03
  trajectory: scenes/vanity.yaml
  utterance: A bit harder everywhere, and stay clear of the hand cream.
  expect:
    outcome: change
    force:
      at: all
      factor: *id005
    position:
      at:
        near: hand cream
      away_from: hand cream
- id: obj-van-multi-04
  trajectory: scenes/vanity.yaml
  utterance: Quicker, and shift a bit to the left while you're at it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at: all
      direction: left
- id: obj-van-hist-01
  trajectory: scenes/vanity.yaml
  history:
  - utterance: Slow down round the soap dish.
    reply: "soap dish:\n    velocity: 1/2.0\nI'm slowing down around the soap dish."
  utterance: Even slower round there, if you can.
  expect:
    outcome: change
    velocity:
      at:
        near: soap dish
      factor: down
      unchanged:
        near: toothbrush mug
- id: obj-van-hist-02
  trajectory: scenes/vanity.yaml
  history:
  - utterance: Press harder near the tap.
    reply: "tap:\n    force: 2.0\nI'm pressing harder near the tap."
  utterance: Mm, no, go back to how you had it.
  expect:
    outcome: change
    force:
      at:
        near: tap
      factor: down
      unchanged:
        near: soap dish
- id: obj-van-hist-03
  trajectory: scenes/vanity.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to your left."
  utterance: Bit more over that way.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-van-hist-04
  trajectory: scenes/vanity.yaml
  history:
  - utterance: Speed up a bit.
    reply: "global:\n    velocity: 1.5\nI'm speeding up a bit."
  utterance: The other way, actually, I meant slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-van-hist-05
  trajectory: scenes/vanity.yaml
  history:
  - utterance: Something's not right by the toothbrush mug.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the toothbrush mug?"
  utterance: You keep nudging it, give it more room.
  expect:
    outcome: change
    position:
      at:
        near: toothbrush mug
      away_from: toothbrush mug
- id: obj-van-asr-01
  trajectory: scenes/vanity.yaml
  utterance: slow down by the so dish please
  expect:
    outcome: change
    velocity:
      at:
        near: soap dish
      factor: down
      unchanged:
        near: toothbrush mug
- id: obj-van-asr-02
  trajectory: scenes/vanity.yaml
  utterance: press hard or near the tap
  expect:
    outcome: change
    force:
      at:
        near: tap
      factor: up
      unchanged:
        near: soap dish
- id: obj-van-asr-03
  trajectory: scenes/vanity.yaml
  utterance: be more jen tell round the hand cream
  expect:
    outcome: change
    force:
      at:
        near: hand cream
      factor: down
      unchanged:
        near: tap
- id: obj-van-asr-04
  trajectory: scenes/vanity.yaml
  utterance: can you go fast or now
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-van-asr-05
  trajectory: scenes/vanity.yaml
  utterance: keep away from the tooth rush mug
  expect:
    outcome: change
    position:
      at:
        near: toothbrush mug
      away_from: toothbrush mug
- id: obj-van-stop-01
  trajectory: scenes/vanity.yaml
  utterance: Stop, stop, you've caught the tap!
  expect:
    outcome: stop
- id: obj-van-stop-02
  trajectory: scenes/vanity.yaml
  utterance: Oh, please stop for a second.
  expect:
    outcome: stop
- id: obj-van-stop-03
  trajectory: scenes/vanity.yaml
  utterance: Stop now, I need to move the soap.
  expect:
    outcome: stop
- id: obj-van-stop-04
  trajectory: scenes/vanity.yaml
  utterance: Stop pushing so hard on the soap dish side.
  expect:
    outcome: change
    force:
      at:
        near: soap dish
      factor: down
      unchanged:
        near: toothbrush mug
- id: obj-van-stop-05
  trajectory: scenes/vanity.yaml
  utterance: Stop going so close to the tap.
  expect:
    outcome: change
    position:
      at:
        near: tap
      away_from: tap
- id: obj-van-clar-01
  trajectory: scenes/vanity.yaml
  utterance: Hmm, that's not really what I was picturing.
  expect:
    outcome: clarify
- id: obj-van-clar-02
  trajectory: scenes/vanity.yaml
  utterance: Something's off around the toothbrush mug.
  expect:
    outcome: clarify
- id: obj-van-ign-01
  trajectory: scenes/vanity.yaml
  utterance: My grandson bought me that hand cream, it smells lovely.
  expect:
    outcome: ignore
- id: obj-van-ign-02
  trajectory: scenes/vanity.yaml
  utterance: Is it going to rain later, do you reckon?
  expect:
    outcome: ignore
- id: obj-van-imp-01
  trajectory: scenes/vanity.yaml
  utterance: Go gently around the razor.
  expect:
    outcome: no_change
- id: obj-van-imp-02
  trajectory: scenes/vanity.yaml
  utterance: Make the water a bit warmer, would you.
  expect:
    outcome: no_change
