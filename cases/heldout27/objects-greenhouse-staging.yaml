# cases/heldout27: held-back set, never tune on it (see README.md)
cases:
- id: obj-grn-vel-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: There's no rush, take your time with it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-grn-vel-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Could you go twice as fast? We'll be here all day otherwise.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: obj-grn-vel-03
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Slow right down near the tomato seedlings, they're ever so delicate.
  expect:
    outcome: change
    velocity:
      at:
        near: tomato seedlings
      factor: down
      unchanged:
        near: watering can
- id: obj-grn-vel-04
  trajectory: scenes/greenhouse-staging.yaml
  utterance: You can whizz along by the bag of compost.
  expect:
    outcome: change
    velocity:
      at:
        near: bag of compost
      factor: up
      unchanged:
        near: geranium pot
- id: obj-grn-frc-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Scrub a lot harder, there's green algae all over the slats.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: obj-grn-frc-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Reduce the pressure by about a third.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.62
      - 0.72
- id: obj-grn-frc-03
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Lighter around the geranium, the leaves snap easily.
  expect:
    outcome: change
    force:
      at:
        near: geranium pot
      factor: down
      unchanged:
        near: bag of compost
- id: obj-grn-frc-04
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Really bear down next to the trowel, it's left muddy marks everywhere.
  expect:
    outcome: change
    force:
      at:
        near: trowel
      factor: up
      unchanged:
        near: watering can
- id: obj-grn-pos-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Don't get so close to the watering can, it's full to the brim.
  expect:
    outcome: change
    position:
      at:
        near: watering can
      away_from: watering can
- id: obj-grn-pos-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Work in a bit tighter to the tomato seedlings, there's soil spilt all round them.
  expect:
    outcome: change
    position:
      at:
        near: tomato seedlings
      toward: tomato seedlings
- id: obj-grn-pos-03
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Give the trowel a bit more room, would you?
  expect:
    outcome: change
    position:
      at:
        near: trowel
      away_from: trowel
- id: obj-grn-pos-04
  trajectory: scenes/greenhouse-staging.yaml
  utterance: You're missing the compost that's spilt by the bag, get in closer to it.
  expect:
    outcome: change
    position:
      at:
        near: bag of compost
      toward: bag of compost
- id: obj-grn-dir-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Can you do the whole lot a little further to the left?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-grn-dir-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Come back towards me a couple of centimetres.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-grn-dir-03
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Move the whole thing a few centimetres to the right.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-grn-stage-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: On your way in, go a bit slower, I always worry you'll clip the pots.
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
      - 26
      - 27
      - 28
- id: obj-grn-stage-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: When you're done and heading off, speed up, no need to dawdle then.
  expect:
    outcome: change
    velocity:
      at:
      - 27
      - 28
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
      - 24
      - 25
      - 26
- id: obj-grn-multi-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Faster, and go a little easier on the pressure.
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
- id: obj-grn-multi-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Slow down by the watering can, and press harder everywhere.
  expect:
    outcome: change
    velocity:
      at:
        near: watering can
      factor: down
      unchanged:
        near: trowel
    force:
      at: all
      factor: up
- id: obj-grn-multi-03
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Reach a bit further forward, and you can push a bit harder too.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-grn-hist-01
  trajectory: scenes/greenhouse-staging.yaml
  history:
  - utterance: Go slower by the trowel.
    reply: "trowel:\n    velocity: 1/2.0\nI'm slowing down near the trowel."
  utterance: Actually, no, the other way, faster there.
  expect:
    outcome: change
    velocity:
      at:
        near: trowel
      factor: up
      unchanged:
        near: watering can
- id: obj-grn-hist-02
  trajectory: scenes/greenhouse-staging.yaml
  history:
  - utterance: Press a little harder.
    reply: "global:\n    force: 1.3\nI'm pressing a little harder."
  utterance: Ooh, that helped, give it a smidge more on top of that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-grn-hist-03
  trajectory: scenes/greenhouse-staging.yaml
  history:
  - utterance: Something's off near the geranium.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the geranium pot?"
  utterance: You're rushing past it.
  expect:
    outcome: change
    velocity:
      at:
        near: geranium pot
      factor: down
      unchanged:
        near: bag of compost
- id: obj-grn-hist-04
  trajectory: scenes/greenhouse-staging.yaml
  history:
  - utterance: Keep away from the seedlings.
    reply: "tomato seedlings:\n    attract: 1/2.0\nI'm keeping further from the seedlings."
  utterance: Forget that, you were fine before.
  expect:
    outcome: change
    position:
      at:
        closest: tomato seedlings
        count: 2
      toward: tomato seedlings
- id: obj-grn-asr-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: go slow or near the watering cam
  expect:
    outcome: change
    velocity:
      at:
        near: watering can
      factor: down
      unchanged:
        near: trowel
- id: obj-grn-asr-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: keep away from the jeremy um pot
  expect:
    outcome: change
    position:
      at:
        near: geranium pot
      away_from: geranium pot
- id: obj-grn-asr-03
  trajectory: scenes/greenhouse-staging.yaml
  utterance: use less presser on it
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-grn-asr-04
  trajectory: scenes/greenhouse-staging.yaml
  utterance: closer to the tomato seed links please
  expect:
    outcome: change
    position:
      at:
        near: tomato seedlings
      toward: tomato seedlings
- id: obj-grn-stop-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Stop! You've knocked a pot over.
  expect:
    outcome: stop
- id: obj-grn-stop-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Stop going so near the compost bag, it's split down the side.
  expect:
    outcome: change
    position:
      at:
        near: bag of compost
      away_from: bag of compost
- id: obj-grn-stop-03
  trajectory: scenes/greenhouse-staging.yaml
  utterance: No, don't stop, carry on as you are.
  expect:
    outcome: ignore
- id: obj-grn-clar-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Oh, I don't like that at all.
  expect:
    outcome: clarify
- id: obj-grn-clar-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: That looks a bit odd by the trowel.
  expect:
    outcome: clarify
- id: obj-grn-ign-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: The tomatoes are coming on lovely this year.
  expect:
    outcome: ignore
- id: obj-grn-imp-01
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Can you open the roof vent? It's sweltering in here.
  expect:
    outcome: no_change
- id: obj-grn-imp-02
  trajectory: scenes/greenhouse-staging.yaml
  utterance: Wipe round the cucumber frame as well while you're there.
  expect:
    outcome: no_change
