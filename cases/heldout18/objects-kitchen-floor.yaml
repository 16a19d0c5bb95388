# cases/heldout18: held-back set, never tune on it (see README.md)
cases:
- id: obj-mop-vel-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Honestly, you could go a lot faster than that, it's only the kitchen floor.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-mop-vel-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Slow it right down, the floor's still wet from earlier and you'll slip about.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.3, 0.6]
- id: obj-mop-vel-03
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Can you speed up when you're going past the bin? Nothing to break there.
  expect:
    outcome: change
    velocity:
      at: {near: pedal bin}
      factor: up
      unchanged: {near: water bowl}
- id: obj-mop-vel-04
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Go about twenty percent slower, if you can.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.77, 0.83]
- id: obj-mop-frc-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: There are muddy paw prints all over, you'll need to scrub much harder than that.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: obj-mop-frc-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Ease up on the pressure a little, the lino's quite old.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-mop-frc-03
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Really scrub by the back door mat, that's where all the mud comes in.
  expect:
    outcome: change
    force:
      at: {near: back door mat}
      factor: up
      unchanged: {near: water bowl}
- id: obj-mop-pos-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Get right in round the table leg, that's where the crumbs collect.
  expect:
    outcome: change
    position:
      at: {near: table leg}
      toward: table leg
- id: obj-mop-pos-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Mind the water bowl, give it a wide berth or you'll tip it.
  expect:
    outcome: change
    position:
      at: {near: water bowl}
      away_from: water bowl
- id: obj-mop-pos-03
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Not so close to the food bowl, he gets funny about anyone near his dinner.
  expect:
    outcome: change
    position:
      at: {near: food bowl}
      away_from: food bowl
- id: obj-mop-pos-04
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Shift the whole thing over to the right a bit, you're missing the strip by the cooker.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-mop-pos-05
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: You keep stopping short, reach a bit further forward.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-mop-stage-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Take it nice and slow when you first come down to the floor.
  expect:
    outcome: change
    velocity:
      at: &id002 [1, 2]
      factor: down
      unchanged: &id001 [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
- id: obj-mop-stage-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: When you're done and heading off, go a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [26, 27]
      factor: up
      unchanged: *id001
- id: obj-mop-stage-03
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Come in to start a lot faster than that, it's painful watching.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: [1.8, 3.0]
      unchanged: *id001
- id: obj-mop-multi-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Round the bowls, slow down and don't press so hard.
  expect:
    outcome: change
    velocity:
      at: {near: water bowl}
      factor: down
      unchanged: {near: table leg}
    force:
      at: {near: food bowl}
      factor: down
      unchanged: {near: pedal bin}
- id: obj-mop-multi-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Faster overall, and a little more pressure by the pedal bin.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: pedal bin}
      factor: up
      unchanged: {near: table leg}
- id: obj-mop-multi-03
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Move it a bit to the left and go gentler everywhere.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position: {at: all, direction: left}
- id: obj-mop-hist-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Hmm, that's a tad too much, knock it back a touch.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-mop-hist-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  history:
  - {utterance: Faster near the back door mat., reply: "back door mat:\n    velocity: 2.0\nI'm speeding\
      \ up near the mat."}
  utterance: Even faster there.
  expect:
    outcome: change
    velocity:
      at: {near: back door mat}
      factor: up
      unchanged: {near: water bowl}
- id: obj-mop-hist-03
  trajectory: scenes/kitchen-floor-mopping.yaml
  history:
  - {utterance: That's not right at all., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change?"}
  utterance: You're going too quick round the bowls.
  expect:
    outcome: change
    velocity:
      at: {near: food bowl}
      factor: down
      unchanged: {near: back door mat}
- id: obj-mop-hist-04
  trajectory: scenes/kitchen-floor-mopping.yaml
  history:
  - {utterance: Keep well away from the table leg., reply: "table leg:\n    attract: 1/2.0\nI'll keep\
      \ away from the table leg."}
  utterance: Scrap that, it was better the way you had it.
  expect:
    outcome: change
    position:
      at: {closest: table leg, count: 2}
      toward: table leg
- id: obj-mop-asr-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: slower round the petal bin
  expect:
    outcome: change
    velocity:
      at: {near: pedal bin}
      factor: down
      unchanged: {near: water bowl}
- id: obj-mop-asr-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: keep away from the water bowel
  expect:
    outcome: change
    position:
      at: {near: water bowl}
      away_from: water bowl
- id: obj-mop-asr-03
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: scrub a bit harder by the back door Matt
  expect:
    outcome: change
    force:
      at: {near: back door mat}
      factor: up
      unchanged: {near: food bowl}
- id: obj-mop-asr-04
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: can you slowdown a bit near the food bull
  expect:
    outcome: change
    velocity:
      at: {near: food bowl}
      factor: down
      unchanged: {near: pedal bin}
- id: obj-mop-stop-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Stop! The cat's just walked in.
  expect: {outcome: stop}
- id: obj-mop-stop-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Stop the mopping, please, I need to get to the back door.
  expect: {outcome: stop}
- id: obj-mop-stop-03
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Can you stop going so near the bin, you keep bashing it.
  expect:
    outcome: change
    position:
      at: {near: pedal bin}
      away_from: pedal bin
- id: obj-mop-stop-04
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Stop scrubbing like you're angry at it, ease off.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-mop-clar-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Nah, that's not what I had in mind.
  expect: {outcome: clarify}
- id: obj-mop-clar-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: I'm not happy with how it looks by the table leg.
  expect: {outcome: clarify}
- id: obj-mop-ign-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: The dog'll only walk mud in again in five minutes.
  expect: {outcome: ignore}
- id: obj-mop-ign-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Do you want a cup of tea? Oh, silly me, you're a robot.
  expect: {outcome: ignore}
- id: obj-mop-imp-01
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Do under the fridge as well while you're down there.
  expect: {outcome: no_change}
- id: obj-mop-imp-02
  trajectory: scenes/kitchen-floor-mopping.yaml
  utterance: Can you use hotter water this time?
  expect: {outcome: no_change}
