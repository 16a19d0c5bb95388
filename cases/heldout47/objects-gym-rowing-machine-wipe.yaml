# cases/heldout47: held-back set, never tune on it (see README.md)
cases:
- id: obj-row-vel-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Could you speed it up a bit? I've got a class coming in at ten.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-row-vel-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Blimey, you're taking forever with that.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-row-vel-03
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Take your time over the screen, no rush there.
  expect:
    outcome: change
    velocity:
      at: {near: monitor}
      factor: down
      unchanged: {near: seat}
- id: obj-row-vel-04
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Knock the speed up by about twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.26]
- id: obj-row-frc-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: You're barely touching it, put some elbow grease into it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-row-frc-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Not so much pressure on the screen, it's only a cheap one.
  expect:
    outcome: change
    force:
      at: {near: monitor}
      factor: down
      unchanged: {near: seat}
- id: obj-row-frc-03
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Press a lot harder on the foot plates, they're filthy.
  expect:
    outcome: change
    force:
      at: [9, 10, 12, 13]
      factor: [1.6, 3.0]
      unchanged: {near: monitor}
- id: obj-row-pos-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Get in closer to the handle, you're missing the grip bits.
  expect:
    outcome: change
    position:
      at: {near: handlebar}
      toward: handlebar
- id: obj-row-pos-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Keep well clear of the bottle holder, my drink's still in it.
  expect:
    outcome: change
    position:
      at: {near: water bottle holder}
      away_from: water bottle holder
- id: obj-row-pos-03
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: A smidge more to the left, you keep missing the edge.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: left
- id: obj-row-pos-04
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Go a little lower on the screen, the bottom edge is still grubby.
  expect:
    outcome: change
    position:
      at: [3, 4]
      direction: down
- id: obj-row-pos-05
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: You need to reach further forward, you're stopping short every time.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: forward
- id: obj-row-pos-06
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Stay nearer the seat when you're doing the back end.
  expect:
    outcome: change
    position:
      at: {near: seat}
      toward: seat
- id: obj-row-stage-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: You can go quicker on the way back out.
  expect:
    outcome: change
    velocity:
      at: [17]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 9, 10, 12, 13, 15, 16]
- id: obj-row-stage-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Slow down while you're swinging in, it makes me jumpy.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 9, 10, 12, 13, 15, 16]
- id: obj-row-multi-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Slower and a bit gentler all round, please.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-row-multi-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Press harder on the seat but hurry up on the screen.
  expect:
    outcome: change
    force:
      at: {near: seat}
      factor: up
      unchanged: {near: monitor}
    velocity:
      at: {near: monitor}
      factor: up
      unchanged: {near: seat}
- id: obj-row-multi-03
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Quicker overall, and keep further away from the handle.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: handlebar}
      away_from: handlebar
- id: obj-row-hist-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  history:
  - {utterance: Be gentler on the display., reply: "monitor:\n    force: 1/2.0\nI'm pressing more gently\
      \ on the monitor."}
  utterance: Softer still, if you can.
  expect:
    outcome: change
    force:
      at: {near: monitor}
      factor: down
      unchanged: {near: seat}
- id: obj-row-hist-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  history:
  - {utterance: Speed up a bit., reply: "global:\n    velocity: 1.5\nI'm going a little faster."}
  utterance: Nah, I preferred it before, change it back.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.8]
- id: obj-row-hist-03
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  history:
  - {utterance: Something's off around the seat., reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change around the seat?"}
  utterance: Just slow down a touch there.
  expect:
    outcome: change
    velocity:
      at: {near: seat}
      factor: down
      unchanged: {near: monitor}
- id: obj-row-hist-04
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  history:
  - {utterance: Move a bit to the left., reply: "global:\n    shift:\n        left: 0.03\nI'm moving a\
      \ little to the left."}
  utterance: Oops, wrong side, I meant the opposite way.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: right
- id: obj-row-asr-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: slow down on the food rests
  expect:
    outcome: change
    velocity:
      at: [9, 10, 12, 13]
      factor: down
      unchanged: {near: monitor}
- id: obj-row-asr-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: scrub harder on the seed people sweat all over it
  expect:
    outcome: change
    force:
      at: {near: seat}
      factor: up
      unchanged: {near: monitor}
- id: obj-row-asr-03
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: less pressure on the Monica please
  expect:
    outcome: change
    force:
      at: {near: monitor}
      factor: down
      unchanged: {near: seat}
- id: obj-row-asr-04
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: go fast her on your way back
  expect:
    outcome: change
    velocity:
      at: [17]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 9, 10, 12, 13, 15, 16]
- id: obj-row-stop-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Whoa, stop, someone's about to use it.
  expect: {outcome: stop}
- id: obj-row-stop-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Please stop, I need to get on it.
  expect: {outcome: stop}
- id: obj-row-stop-03
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Stop pushing so hard on the foot rests.
  expect:
    outcome: change
    force:
      at: [9, 10, 12, 13]
      factor: down
      unchanged: {near: monitor}
- id: obj-row-clar-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Ehh, I dunno about that.
  expect: {outcome: clarify}
- id: obj-row-clar-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: That's not how we normally do it here.
  expect: {outcome: clarify}
- id: obj-row-clar-03
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: The handlebar still doesn't look right to me.
  expect: {outcome: clarify}
- id: obj-row-ign-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Are you coming to spin class later, Dave?
  expect: {outcome: ignore}
- id: obj-row-ign-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Gosh, this place gets packed on a Monday.
  expect: {outcome: ignore}
- id: obj-row-imp-01
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Give the kettlebells a quick wipe as well while you're over there.
  expect: {outcome: no_change}
- id: obj-row-imp-02
  trajectory: scenes/gym-rowing-machine-wipe.yaml
  utterance: Go slower round the heart rate strap.
  expect: {outcome: no_change}
