# cases/heldout41: held-back set, never tune on it (see README.md)
cases:
- id: obj-amb-vel-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Can you get a move on? We've got another job coming in.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-amb-vel-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Woah, that's way too fast for a wet cloth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-amb-vel-03
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Try doing it at about half the speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-amb-vel-04
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Take it nice and slow round the defib, the leads are hanging loose.
  expect:
    outcome: change
    velocity:
      at: {near: defibrillator}
      factor: down
      unchanged: {near: sharps bin}
- id: obj-amb-frc-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: You'll need to scrub harder than that, there's dried blood on there.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-amb-frc-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Lighter pressure by the clipboard, you'll smudge the paperwork.
  expect:
    outcome: change
    force:
      at: {near: clipboard}
      factor: down
      unchanged: {near: defibrillator}
- id: obj-amb-frc-03
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Could you press a little bit firmer all over?
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-amb-pos-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Get in closer to the oxygen cylinder, there's a sticky patch right next to it.
  expect:
    outcome: change
    position:
      at: {near: oxygen cylinder}
      toward: oxygen cylinder
- id: obj-amb-pos-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Can you wipe nearer the gloves? That's where it's mucky.
  expect:
    outcome: change
    position:
      at: {near: box of gloves}
      toward: box of gloves
- id: obj-amb-pos-03
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Keep well clear of the sharps bin, please.
  expect:
    outcome: change
    position:
      at: {near: sharps bin}
      away_from: sharps bin
- id: obj-amb-pos-04
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Not so close to the suction, you'll knock the tubing off.
  expect:
    outcome: change
    position:
      at: {near: suction unit}
      away_from: suction unit
- id: obj-amb-pos-05
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Your strokes want to be a couple of centimetres further to the right.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-amb-pos-06
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Reach a bit further forward, you're not getting right to the far edge.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-amb-stage-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: You can go faster once you're heading back to your dock.
  expect:
    outcome: change
    velocity:
      at: [21, 22]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
- id: obj-amb-stage-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Slow down on the way in, before you start wiping.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-amb-multi-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Quicker, and put a bit more elbow grease into it.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-amb-multi-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Slow down and go gentler around the box of gloves, the cardboard's falling apart.
  expect:
    outcome: change
    velocity:
      at: {near: box of gloves}
      factor: down
      unchanged: {near: defibrillator}
    force:
      at: {near: box of gloves}
      factor: down
      unchanged: {near: defibrillator}
- id: obj-amb-multi-03
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Go quicker overall, but keep your distance from the oxygen bottle.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: oxygen cylinder}
      away_from: oxygen cylinder
- id: obj-amb-hist-01
  trajectory: scenes/ambulance-side-bench.yaml
  history:
  - {utterance: 'Slow it down a bit, would you?', reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: A touch more of that, mate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-amb-hist-02
  trajectory: scenes/ambulance-side-bench.yaml
  history:
  - {utterance: Press harder on the bench., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Hang on, that's too much now, put the pressure back to what it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.6]
- id: obj-amb-hist-03
  trajectory: scenes/ambulance-side-bench.yaml
  history:
  - {utterance: Go gentler near the suction unit., reply: "suction unit:\n    force: 1/2.0\nI'll be gentler near\
      \ the suction unit."}
  utterance: Sorry, I meant the sharps bin, not the suction.
  expect:
    outcome: change
    force:
      at: {near: sharps bin}
      factor: down
- id: obj-amb-hist-04
  trajectory: scenes/ambulance-side-bench.yaml
  history:
  - {utterance: 'Hmm, something''s off round the defibrillator.', reply: "global:\n    clarification: true\nWhat\
      \ would you like me to change around the defibrillator?"}
  utterance: You keep barging into it, give it more room.
  expect:
    outcome: change
    position:
      at: {near: defibrillator}
      away_from: defibrillator
- id: obj-amb-asr-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: go slow a round the deaf fib
  expect:
    outcome: change
    velocity:
      at: {near: defibrillator}
      factor: down
      unchanged: {near: sharps bin}
- id: obj-amb-asr-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: press hard a on the bench
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-amb-asr-03
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: keep away from the shops bin
  expect:
    outcome: change
    position:
      at: {near: sharps bin}
      away_from: sharps bin
- id: obj-amb-asr-04
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: be jen tell a round the clip bored
  expect:
    outcome: change
    force:
      at: {near: clipboard}
      factor: down
      unchanged: {near: suction unit}
- id: obj-amb-stop-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Stop! Stop, the crew need the bench now.
  expect: {outcome: stop}
- id: obj-amb-stop-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Stop the wiping, we've got a patient coming on board.
  expect: {outcome: stop}
- id: obj-amb-stop-03
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Stop scrubbing so hard, it's only vinyl.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-amb-clar-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Hmm. That's not quite what I had in mind.
  expect: {outcome: clarify}
- id: obj-amb-clar-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Erm, can you do it differently near the clipboard?
  expect: {outcome: clarify}
- id: obj-amb-clar-03
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: I don't like how you're going about that.
  expect: {outcome: clarify}
- id: obj-amb-ign-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Did you hear control? They're sending us over to Harlow.
  expect: {outcome: ignore}
- id: obj-amb-ign-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Fancy a brew when we get back to station, Dave?
  expect: {outcome: ignore}
- id: obj-amb-imp-01
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Give the stretcher a wipe as well while you're at it.
  expect: {outcome: no_change}
- id: obj-amb-imp-02
  trajectory: scenes/ambulance-side-bench.yaml
  utterance: Slow down when you get to the drugs bag.
  expect: {outcome: no_change}
