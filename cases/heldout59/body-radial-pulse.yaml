# cases/heldout59: held-back set, never tune on it (see README.md)
cases:
- id: vel-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: Could you slow it all down a bit? I get nervous around machines.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: vel-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: You're rushing, love. Take your time.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: Honestly, you can move a good deal quicker than that, I won't break.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-pulse-04
  trajectory: scenes/radial-pulse.yaml
  utterance: Gosh, you're slow as a tortoise this morning.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-pulse-05
  trajectory: scenes/radial-pulse.yaml
  utterance: Ease off the speed when you get over to my elbow.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: frc-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: That's digging in quite hard, can you lighten up?
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: You'll never find it like that, push in a touch more.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: Much lighter on the inside of my elbow, I bruise ever so easily.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [0.33, 0.56]
      unchanged: {near: left wrist}
- id: frc-pulse-04
  trajectory: scenes/radial-pulse.yaml
  utterance: A firmer touch on the wrist, please.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: up
      unchanged: {near: left elbow}
- id: frc-pulse-05
  trajectory: scenes/radial-pulse.yaml
  utterance: Half the pressure, if you would.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: Slide over to the left a little, the beat's more on the thumb side.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      direction: left
- id: pos-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: Can you shift it a fraction to my right?
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: pos-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: Come a little further forward, towards my fingers.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      direction: forward
- id: pos-pulse-04
  trajectory: scenes/radial-pulse.yaml
  utterance: Go a bit further up my arm from the wrist.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-pulse-05
  trajectory: scenes/radial-pulse.yaml
  utterance: Keep off my hand, you're nearly on my palm.
  expect:
    outcome: change
    position:
      at: {closest: left hand, count: 2}
      away_from: left hand
- id: pos-pulse-06
  trajectory: scenes/radial-pulse.yaml
  utterance: Tuck in closer to the crook of my elbow, that's where it is.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: stage-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: Take it slower on the way in, you made me jump.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: &id001 [3, 4, 5, 8, 9]
- id: stage-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: When you're done you can whip back out of the way quicker.
  expect:
    outcome: change
    velocity:
      at: [11]
      factor: up
      unchanged: *id001
- id: stage-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: Coming towards me you can be a little brisker.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: [1.05, 1.7]
      unchanged: *id001
- id: multi-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: Slower please, and don't be so heavy-handed with it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: Speed up a bit generally, and lighter at my elbow please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.7]
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: multi-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: Nudge it left a bit and press slightly harder.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      direction: left
    force:
      at: all
      factor: [1.05, 1.6]
- id: hist-pulse-01
  trajectory: scenes/radial-pulse.yaml
  history:
  - {utterance: Shift a little to the left., reply: "global:\n    shift:\n        left: 0.02\nI'm moving\
      \ a little to the left."}
  utterance: A touch further.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      direction: left
- id: hist-pulse-02
  trajectory: scenes/radial-pulse.yaml
  history:
  - {utterance: Press harder on my wrist., reply: "left wrist:\n    force: 2.0\nI'm pressing harder at\
      \ your wrist."}
  utterance: Ooh no, too much, put it back how it was.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: hist-pulse-03
  trajectory: scenes/radial-pulse.yaml
  history:
  - {utterance: Something's not right., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change?"}
  utterance: You're whizzing about all over the place.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-pulse-04
  trajectory: scenes/radial-pulse.yaml
  history:
  - {utterance: Move closer to my elbow., reply: "left elbow:\n    attract: 2.0\nI'm moving closer to\
      \ your elbow."}
  utterance: Oh no, wrong way, go the opposite way.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
- id: hist-pulse-05
  trajectory: scenes/radial-pulse.yaml
  history:
  - {utterance: Gentler at my wrist., reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."}
  utterance: Sorry pet, I meant my elbow, the wrist was fine.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
- id: asr-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: press a bit firm or on my risk
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [1.05, 1.8]
      unchanged: {near: left elbow}
- id: asr-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: slow down when your at my el bow
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: asr-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: could you be a bit jen tell her
  expect:
    outcome: change
    force:
      at: all
      factor: [0.55, 0.95]
- id: asr-pulse-04
  trajectory: scenes/radial-pulse.yaml
  utterance: shift it a hair to the write
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: asr-pulse-05
  trajectory: scenes/radial-pulse.yaml
  utterance: your going weigh to fast for me
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: stop-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: Ah, stop it, stop, that's nipping my skin!
  expect: {outcome: stop}
- id: stop-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: Okay, stop please, I need the loo.
  expect: {outcome: stop}
- id: stop-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: Could you stop a moment, my arm's gone dead.
  expect: {outcome: stop}
- id: stop-pulse-04
  trajectory: scenes/radial-pulse.yaml
  utterance: No need to stop, you're doing grand, carry on.
  expect: {outcome: ignore}
- id: clar-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: Mm, that's not quite right somehow.
  expect: {outcome: clarify}
- id: clar-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: Something feels funny at my elbow.
  expect: {outcome: clarify}
- id: clar-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: Ooh. I don't know about this.
  expect: {outcome: clarify}
- id: ign-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: My granddaughter's a nurse at the Royal Free, you know.
  expect: {outcome: ignore}
- id: ign-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: Is it nearly lunchtime?
  expect: {outcome: no_change}
- id: ign-pulse-03
  trajectory: scenes/radial-pulse.yaml
  utterance: Sorry, I was talking to my husband.
  expect: {outcome: ignore}
- id: imp-pulse-01
  trajectory: scenes/radial-pulse.yaml
  utterance: Check the one in my neck instead.
  expect: {outcome: no_change}
- id: imp-pulse-02
  trajectory: scenes/radial-pulse.yaml
  utterance: Can you warm your fingertip up first? It's freezing.
  expect: {outcome: no_change}
