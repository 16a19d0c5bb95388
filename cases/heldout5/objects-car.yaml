# cases/heldout5: held-back set, never tune on it (see README.md)
cases:
- id: obj-car-vel-01
  trajectory: scenes/car.yaml
  utterance: Could you slow down a touch? It's making me a bit nervous.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-car-vel-02
  trajectory: scenes/car.yaml
  utterance: Take it easy round the steering wheel, you're whizzing past it.
  expect:
    outcome: change
    velocity:
      at:
        near: steering wheel
      factor: down
      unchanged:
        near: sat nav screen
- id: obj-car-vel-03
  trajectory: scenes/car.yaml
  utterance: You can get a move on, honestly, we haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-car-vel-04
  trajectory: scenes/car.yaml
  utterance: Go quicker along by the cup holder, there's nothing much to clean there.
  expect:
    outcome: change
    velocity:
      at:
        near: cup holder
      factor: up
      unchanged:
        near: steering wheel
- id: obj-car-vel-05
  trajectory: scenes/car.yaml
  utterance: Speed up a little by the air vent, you're crawling there.
  expect:
    outcome: change
    velocity:
      at:
        near: air vent
      factor: up
      unchanged:
        near: cup holder
- id: obj-car-frc-01
  trajectory: scenes/car.yaml
  utterance: Scrub a bit harder round the gear stick, it's all sticky.
  expect:
    outcome: change
    force:
      at:
        near: gear stick
      factor: up
      unchanged:
        near: steering wheel
- id: obj-car-frc-02
  trajectory: scenes/car.yaml
  utterance: Ease off the pressure near the sat nav screen, I don't want it scratched.
  expect:
    outcome: change
    force:
      at:
        near: sat nav screen
      factor: down
      unchanged:
        near: cup holder
- id: obj-car-frc-03
  trajectory: scenes/car.yaml
  utterance: Not so heavy-handed, please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-car-frc-04
  trajectory: scenes/car.yaml
  utterance: You could lean on it a lot more, that's barely touching it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: obj-car-pos-01
  trajectory: scenes/car.yaml
  utterance: Keep well away from the steering wheel.
  expect:
    outcome: change
    position:
      at:
        near: steering wheel
      away_from: steering wheel
- id: obj-car-pos-02
  trajectory: scenes/car.yaml
  utterance: Get in closer to the cup holder, there's crumbs all round it.
  expect:
    outcome: change
    position:
      at:
        near: cup holder
      toward: cup holder
- id: obj-car-pos-03
  trajectory: scenes/car.yaml
  utterance: Shift over a bit to the left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-car-pos-04
  trajectory: scenes/car.yaml
  utterance: Could you go a little further forward, toward the windscreen?
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-car-pos-05
  trajectory: scenes/car.yaml
  utterance: Don't come so close to the sat nav screen.
  expect:
    outcome: change
    position:
      at:
        near: sat nav screen
      away_from: sat nav screen
- id: obj-car-pos-06
  trajectory: scenes/car.yaml
  utterance: Go a bit lower, would you.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-car-stage-01
  trajectory: scenes/car.yaml
  utterance: Slower on the way in, please, it startles me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
- id: obj-car-stage-02
  trajectory: scenes/car.yaml
  utterance: Once you've finished wiping you can zip back out quicker.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: up
      unchanged: *id001
- id: obj-car-multi-01
  trajectory: scenes/car.yaml
  utterance: Slow down and press a bit harder.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-car-multi-02
  trajectory: scenes/car.yaml
  utterance: Press lighter on the gear stick, and you can go faster overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: gear stick
      factor: down
      unchanged:
        near: steering wheel
- id: obj-car-multi-03
  trajectory: scenes/car.yaml
  utterance: Stay away from the steering wheel and go slower round the sat nav screen.
  expect:
    outcome: change
    position:
      at:
        near: steering wheel
      away_from: steering wheel
    velocity:
      at:
        near: sat nav screen
      factor: down
      unchanged:
        near: steering wheel
- id: obj-car-hist-01
  trajectory: scenes/car.yaml
  history:
  - utterance: Slow down near the air vent.
    reply: "air vent:\n    velocity: 1/2.0\nI'm slowing down near the air vent."
  utterance: Even slower there.
  expect:
    outcome: change
    velocity:
      at:
        near: air vent
      factor: down
      unchanged:
        near: cup holder
- id: obj-car-hist-02
  trajectory: scenes/car.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Hmm, no, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-car-hist-03
  trajectory: scenes/car.yaml
  history:
  - utterance: That doesn't seem right near the gear stick.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the gear stick?"
  utterance: You're rubbing it too hard.
  expect:
    outcome: change
    force:
      at:
        near: gear stick
      factor: down
      unchanged:
        near: steering wheel
- id: obj-car-hist-04
  trajectory: scenes/car.yaml
  history:
  - utterance: Move closer to the cup holder.
    reply: "cup holder:\n    attract: 2.0\nI'm moving closer to the cup holder."
  utterance: Other way, sorry.
  expect:
    outcome: change
    position:
      at:
        near: cup holder
      away_from: cup holder
- id: obj-car-hist-05
  trajectory: scenes/car.yaml
  history:
  - utterance: Press harder by the sat nav screen.
    reply: "sat nav screen:\n    force: 2.0\nI'm pressing harder by the sat nav screen."
  utterance: No, I meant the steering wheel.
  expect:
    outcome: change
    force:
      at:
        near: steering wheel
      factor: up
      unchanged:
        near: cup holder
- id: obj-car-asr-01
  trajectory: scenes/car.yaml
  utterance: slow down by the cop holder
  expect:
    outcome: change
    velocity:
      at:
        near: cup holder
      factor: down
      unchanged:
        near: steering wheel
- id: obj-car-asr-02
  trajectory: scenes/car.yaml
  utterance: press hard or on the gear stick
  expect:
    outcome: change
    force:
      at:
        near: gear stick
      factor: up
      unchanged:
        near: steering wheel
- id: obj-car-asr-03
  trajectory: scenes/car.yaml
  utterance: keep away from the sad nav screen
  expect:
    outcome: change
    position:
      at:
        near: sat nav screen
      away_from: sat nav screen
- id: obj-car-asr-04
  trajectory: scenes/car.yaml
  utterance: you can go fast or now
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-car-asr-05
  trajectory: scenes/car.yaml
  utterance: slower by the steering will
  expect:
    outcome: change
    velocity:
      at:
        near: steering wheel
      factor: down
      unchanged:
        near: cup holder
- id: obj-car-stop-01
  trajectory: scenes/car.yaml
  utterance: Stop, stop, there's something in the way!
  expect: &id002
    outcome: stop
- id: obj-car-stop-02
  trajectory: scenes/car.yaml
  utterance: Oh no, stop the robot please.
  expect: *id002
- id: obj-car-stop-03
  trajectory: scenes/car.yaml
  utterance: Stop now, I've changed my mind.
  expect: *id002
- id: obj-car-stop-04
  trajectory: scenes/car.yaml
  utterance: Stop going so near the steering wheel.
  expect:
    outcome: change
    position:
      at:
        near: steering wheel
      away_from: steering wheel
- id: obj-car-stop-05
  trajectory: scenes/car.yaml
  utterance: Stop pressing so hard round the cup holder.
  expect:
    outcome: change
    force:
      at:
        near: cup holder
      factor: down
      unchanged:
        near: steering wheel
- id: obj-car-clar-01
  trajectory: scenes/car.yaml
  utterance: Hmm, that's not quite what I had in mind.
  expect: &id003
    outcome: clarify
- id: obj-car-clar-02
  trajectory: scenes/car.yaml
  utterance: Something's off around the air vent.
  expect: *id003
- id: obj-car-ign-01
  trajectory: scenes/car.yaml
  utterance: Did you remember to lock the car?
  expect: &id004
    outcome: ignore
- id: obj-car-ign-02
  trajectory: scenes/car.yaml
  utterance: My daughter bought me this car last spring.
  expect: *id004
- id: obj-car-imp-01
  trajectory: scenes/car.yaml
  utterance: Be careful near the radio knob.
  expect: &id005
    outcome: no_change
- id: obj-car-imp-02
  trajectory: scenes/car.yaml
  utterance: Wipe the rear-view mirror as well while you're at it.
  expect: *id005
- id: obj-car-imp-03
  trajectory: scenes/car.yaml
  utterance: Can you turn the air conditioning down a notch?
  expect: *id005
