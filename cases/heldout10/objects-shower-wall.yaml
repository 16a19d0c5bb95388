# cases/heldout10: held-back set, never tune on it (see README.md)
cases:
- id: obj-shw-vel-01
  trajectory: scenes/shower-wall.yaml
  utterance: Could you scrub a bit quicker? We'll be here all day at this rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-shw-vel-02
  trajectory: scenes/shower-wall.yaml
  utterance: Ooh, that's going too fast for my liking, slow it right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-shw-vel-03
  trajectory: scenes/shower-wall.yaml
  utterance: Take it nice and steady across the tiles, half the speed you're doing now.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.48
      - 0.52
- id: obj-shw-vel-04
  trajectory: scenes/shower-wall.yaml
  utterance: Go slower around the grab rail, it's a bit loose.
  expect:
    outcome: change
    velocity:
      at:
        near: grab rail
      factor: down
      unchanged:
        near: soap dish
- id: obj-shw-frc-01
  trajectory: scenes/shower-wall.yaml
  utterance: You can scrub harder than that, the grout's filthy.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-shw-frc-02
  trajectory: scenes/shower-wall.yaml
  utterance: Ease off the pressure a touch.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-shw-frc-03
  trajectory: scenes/shower-wall.yaml
  utterance: Press a lot harder by the mixer tap, there's limescale there.
  expect:
    outcome: change
    force:
      at:
        near: mixer tap
      factor: up
      unchanged:
        near: soap dish
- id: obj-shw-frc-04
  trajectory: scenes/shower-wall.yaml
  utterance: Not so heavy-handed near the soap dish, please, it chips easily.
  expect:
    outcome: change
    force:
      at:
        near: soap dish
      factor: down
      unchanged:
        near: grab rail
- id: obj-shw-pos-01
  trajectory: scenes/shower-wall.yaml
  utterance: Get in closer to the soap dish, there's gunk behind it.
  expect:
    outcome: change
    position:
      at:
        near: soap dish
      toward: soap dish
- id: obj-shw-pos-02
  trajectory: scenes/shower-wall.yaml
  utterance: Can you work your way nearer the grab rail? That bit's been missed.
  expect:
    outcome: change
    position:
      at:
        near: grab rail
      toward: grab rail
- id: obj-shw-pos-03
  trajectory: scenes/shower-wall.yaml
  utterance: Keep well clear of the mixer tap, you'll knock it on.
  expect:
    outcome: change
    position:
      at:
        near: mixer tap
      away_from: mixer tap
- id: obj-shw-pos-04
  trajectory: scenes/shower-wall.yaml
  utterance: You're getting awfully close to the grab rail there.
  expect:
    outcome: change
    position:
      at:
        near: grab rail
      away_from: grab rail
- id: obj-shw-pos-05
  trajectory: scenes/shower-wall.yaml
  utterance: Shift the whole thing a little to the right, you're missing the tiles by the door.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-shw-pos-06
  trajectory: scenes/shower-wall.yaml
  utterance: Could you scrub a bit higher up the wall?
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-shw-stage-01
  trajectory: scenes/shower-wall.yaml
  utterance: Slow down when you're coming in towards the wall.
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
- id: obj-shw-stage-02
  trajectory: scenes/shower-wall.yaml
  utterance: Once you're done, you can pull away from the wall quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 15
      - 16
      factor: up
      unchanged: *id001
- id: obj-shw-stage-03
  trajectory: scenes/shower-wall.yaml
  utterance: Be a bit more careful as you come back off the wall, there's no rush.
  expect:
    outcome: change
    velocity:
      at:
      - 15
      - 16
      factor: down
      unchanged: *id001
- id: obj-shw-multi-01
  trajectory: scenes/shower-wall.yaml
  utterance: Slower, and not so hard either.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-shw-multi-02
  trajectory: scenes/shower-wall.yaml
  utterance: Speed up a bit overall but go gentle round the soap dish.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: soap dish
      factor: down
      unchanged:
        near: grab rail
- id: obj-shw-multi-03
  trajectory: scenes/shower-wall.yaml
  utterance: Press harder on the tiles and stay further away from the mixer tap.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    position:
      at:
        near: mixer tap
      away_from: mixer tap
- id: obj-shw-hist-01
  trajectory: scenes/shower-wall.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Even slower than that, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-shw-hist-02
  trajectory: scenes/shower-wall.yaml
  history:
  - utterance: Press harder on the tiles.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Hmm, no, go back to the pressure you had before.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: obj-shw-hist-03
  trajectory: scenes/shower-wall.yaml
  history:
  - utterance: That's not quite what I wanted.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Too much welly, if I'm honest.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-shw-hist-04
  trajectory: scenes/shower-wall.yaml
  history:
  - utterance: Move closer to the grab rail.
    reply: "grab rail:\n    attract: 2.0\nI'll move closer to the grab rail."
  utterance: No, sorry, I meant the soap dish.
  expect:
    outcome: change
    position:
      at:
        near: soap dish
      toward: soap dish
- id: obj-shw-asr-01
  trajectory: scenes/shower-wall.yaml
  utterance: go slow her on the tiles please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-shw-asr-02
  trajectory: scenes/shower-wall.yaml
  utterance: be jen tell near the mix a tap
  expect:
    outcome: change
    force:
      at:
        near: mixer tap
      factor: down
      unchanged:
        near: soap dish
- id: obj-shw-asr-03
  trajectory: scenes/shower-wall.yaml
  utterance: fast or please were nearly done
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-shw-stop-01
  trajectory: scenes/shower-wall.yaml
  utterance: Stop, you've gone and knocked the shampoo off.
  expect: &id002
    outcome: stop
- id: obj-shw-stop-02
  trajectory: scenes/shower-wall.yaml
  utterance: Please stop for a moment, the water's in my eyes.
  expect: *id002
- id: obj-shw-stop-03
  trajectory: scenes/shower-wall.yaml
  utterance: Whoa, stop right there.
  expect: *id002
- id: obj-shw-stop-04
  trajectory: scenes/shower-wall.yaml
  utterance: Stop now, I need to sit down.
  expect: *id002
- id: obj-shw-stop-05
  trajectory: scenes/shower-wall.yaml
  utterance: Can you stop leaning on it so heavily?
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-shw-stop-06
  trajectory: scenes/shower-wall.yaml
  utterance: Stop going so near the mixer tap.
  expect:
    outcome: change
    position:
      at:
        near: mixer tap
      away_from: mixer tap
- id: obj-shw-clar-01
  trajectory: scenes/shower-wall.yaml
  utterance: Something about that doesn't sit right with me.
  expect: &id003
    outcome: clarify
- id: obj-shw-clar-02
  trajectory: scenes/shower-wall.yaml
  utterance: No, that's not how my carer does it.
  expect: *id003
- id: obj-shw-ign-01
  trajectory: scenes/shower-wall.yaml
  utterance: My son-in-law put these tiles up last spring.
  expect:
    outcome: ignore
- id: obj-shw-ign-02
  trajectory: scenes/shower-wall.yaml
  utterance: Are you waterproof, then?
  expect: &id004
    outcome: no_change
- id: obj-shw-imp-01
  trajectory: scenes/shower-wall.yaml
  utterance: Turn the water up hotter, would you?
  expect: *id004
- id: obj-shw-imp-02
  trajectory: scenes/shower-wall.yaml
  utterance: Give the shower screen a wipe as well while you're there.
  expect: *id004
- id: obj-shw-imp-03
  trajectory: scenes/shower-wall.yaml
  utterance: Scrub round the towel hook too.
  expect: *id004
