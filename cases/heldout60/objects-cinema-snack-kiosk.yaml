# cases/heldout60: held-back set, never tune on it (see README.md)
cases:
- id: obj-cin-vel-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: We've got a queue building up, can you speed it up a lot?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-cin-vel-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Slow down a smidge, you're flicking crumbs everywhere.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-cin-vel-03
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Knock it up by twenty percent, speed-wise.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: obj-cin-vel-04
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Take it nice and slow going past the popcorn machine.
  expect:
    outcome: change
    velocity:
      at: {near: popcorn machine}
      factor: down
      unchanged: [4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16]
- id: obj-cin-frc-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Put some elbow grease into it, there's dried cola all over.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-cin-frc-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Go lighter around the card machine, it's kinda wobbly.
  expect:
    outcome: change
    force:
      at: {near: card machine}
      factor: down
      unchanged: [6, 7, 8, 9, 10, 11, 14, 15, 16, 17, 18]
- id: obj-cin-frc-03
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Press about twice as hard as you are now.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: obj-cin-pos-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Get right in close to the napkins, there's a sticky patch under there.
  expect:
    outcome: change
    position:
      at: {near: napkin holder}
      toward: napkin holder
- id: obj-cin-pos-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Don't get so close to the sauce bottles, you'll tip them over.
  expect:
    outcome: change
    position:
      at: {near: sauce bottles}
      away_from: sauce bottles
- id: obj-cin-pos-03
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Reach a bit further forward, would you?
  expect:
    outcome: change
    position:
      at: &id001 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      direction: forward
- id: obj-cin-pos-04
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Pull it back towards my side a little.
  expect:
    outcome: change
    position:
      at: *id001
      direction: back
- id: obj-cin-pos-05
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Scoot over to the left some.
  expect:
    outcome: change
    position:
      at: *id001
      direction: left
- id: obj-cin-pos-06
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Can you work a bit more over to the right-hand side?
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-cin-stage-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Once you're done and lifting off, you can whizz back quicker.
  expect:
    outcome: change
    velocity:
      at: [19, 20]
      factor: up
      unchanged: &id002 [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
- id: obj-cin-stage-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Slow down on the way in, before you touch the counter.
  expect:
    outcome: change
    velocity:
      at: [2, 3]
      factor: down
      unchanged: *id002
- id: obj-cin-multi-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Quicker, and press a bit harder while you're at it.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-cin-multi-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Less pressure near the till, and keep your distance from it too.
  expect:
    outcome: change
    force:
      at: {near: till}
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 16, 17, 18]
    position:
      at: {near: till}
      away_from: till
- id: obj-cin-multi-03
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Less welly on it, and shift over to the right a little.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: *id001
      direction: right
- id: obj-cin-hist-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  history:
  - {utterance: 'Faster, please.', reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Too much, knock it back a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.95]
- id: obj-cin-hist-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  history:
  - {utterance: Keep away from the popcorn machine., reply: "popcorn machine:\n    attract: 1/2.0\nI'll keep away\
      \ from the popcorn machine."}
  utterance: Even further from it than that.
  expect:
    outcome: change
    position:
      at: {closest: popcorn machine, count: 2}
      away_from: popcorn machine
- id: obj-cin-hist-03
  trajectory: scenes/cinema-snack-kiosk.yaml
  history:
  - {utterance: Go gentler on the napkin holder., reply: "napkin holder:\n    force: 1/2.0\nI'll be gentler on the\
      \ napkin holder."}
  utterance: Sorry, I meant the card machine, not the napkins.
  expect:
    outcome: change
    force:
      at: {near: card machine}
      factor: down
      unchanged: [11, 14, 15, 16, 17, 18]
- id: obj-cin-hist-04
  trajectory: scenes/cinema-snack-kiosk.yaml
  history:
  - {utterance: 'Could you go easier?', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: The pushing. Less of it.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-cin-asr-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: slow down by the pop con machine
  expect:
    outcome: change
    velocity:
      at: {near: popcorn machine}
      factor: down
      unchanged: [4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16]
- id: obj-cin-asr-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: you're pressing to hard near the nap can holder
  expect:
    outcome: change
    force:
      at: {near: napkin holder}
      factor: down
      unchanged: [4, 5, 11, 12, 13, 14, 15, 16, 17, 18]
- id: obj-cin-asr-03
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: get closer to the straw dispense her
  expect:
    outcome: change
    position:
      at: {near: straw dispenser}
      toward: straw dispenser
- id: obj-cin-asr-04
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: a bit light are on the pressure please
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-cin-stop-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Stop, stop, stop, there's a kid's hand there!
  expect: {outcome: stop}
- id: obj-cin-stop-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Right, please stop for now.
  expect: {outcome: stop}
- id: obj-cin-stop-03
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Stop going so close to the till, it keeps beeping.
  expect:
    outcome: change
    position:
      at: {near: till}
      away_from: till
- id: obj-cin-clar-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Eh, that looks off somehow.
  expect: {outcome: clarify}
- id: obj-cin-clar-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Hang on, something's not right over by the paper cups.
  expect: {outcome: clarify}
- id: obj-cin-clar-03
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Nah, that's not it at all, mate.
  expect: {outcome: clarify}
- id: obj-cin-ign-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Two large salted and a diet cola, coming right up.
  expect: {outcome: ignore}
- id: obj-cin-ign-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Screen three's running twenty minutes late tonight.
  expect: {outcome: ignore}
- id: obj-cin-imp-01
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Be careful round the hot dog roller.
  expect: {outcome: no_change}
- id: obj-cin-imp-02
  trajectory: scenes/cinema-snack-kiosk.yaml
  utterance: Slow down by the slush machine, the lid's loose.
  expect: {outcome: no_change}
