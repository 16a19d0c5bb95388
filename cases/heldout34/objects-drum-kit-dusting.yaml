# cases/heldout34: held-back set, never tune on it (see README.md)
cases:
- id: obj-drm-vel-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: That's painfully slow, you can go quicker than that.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-drm-vel-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Take your time over the cymbals, they swing about if you rush them.
  expect:
    outcome: change
    velocity:
      at: [9, 10, 21, 22]
      factor: down
      unchanged: [3, 4, 12, 13, 15, 16, 18, 19]
- id: obj-drm-vel-03
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Just a touch faster, if you would, duck.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-drm-vel-04
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Can you go at half the speed you're doing at the moment?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-drm-frc-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Lighter on the snare, the skin on it is brand new.
  expect:
    outcome: change
    force:
      at: {near: snare drum}
      factor: down
      unchanged: [18, 19, 21, 22]
- id: obj-drm-frc-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: You're barely touching them, press down properly.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-drm-frc-03
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Use a lot less force, the chrome scratches easily.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-drm-pos-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Get in closer to the floor tom, you're missing the rim.
  expect:
    outcome: change
    position:
      at: {near: floor tom}
      toward: floor tom
- id: obj-drm-pos-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Not so close to the hi-hat, please.
  expect:
    outcome: change
    position:
      at: {near: hi-hat}
      away_from: hi-hat
- id: obj-drm-pos-03
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Could you keep a bit further off the ride?
  expect:
    outcome: change
    position:
      at: {near: ride cymbal}
      away_from: ride cymbal
- id: obj-drm-pos-04
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Budge over to my left a little.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-drm-pos-05
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Hold the duster a little higher up, please.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-drm-pos-06
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Work nearer the snare, that's the dustiest one by far.
  expect:
    outcome: change
    position:
      at: {near: snare drum}
      toward: snare drum
- id: obj-drm-stage-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: When you're done and heading off, you can hurry up.
  expect:
    outcome: change
    velocity:
      at: [23, 24]
      factor: up
      unchanged: [3, 4, 6, 7, 9, 10, 12, 13, 15, 16, 18, 19]
- id: obj-drm-stage-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Come in more slowly at the beginning, you made me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 6, 7, 9, 10, 12, 13, 15, 16, 18, 19]
- id: obj-drm-multi-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Slow down a bit and ease up on the pressure too.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-drm-multi-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Faster on the toms, but not so hard on the cymbals.
  expect:
    outcome: change
    velocity:
      at: [12, 13, 18, 19]
      factor: up
      unchanged: [9, 10, 21, 22]
    force:
      at: [9, 10, 21, 22]
      factor: down
      unchanged: [3, 4, 12, 13, 18, 19]
- id: obj-drm-multi-03
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Go closer to the crash cymbal and take it slower there.
  expect:
    outcome: change
    position:
      at: {near: crash cymbal}
      toward: crash cymbal
    velocity:
      at: {near: crash cymbal}
      factor: down
      unchanged: [15, 16, 18, 19]
- id: obj-drm-hist-01
  trajectory: scenes/drum-kit-dusting.yaml
  history:
  - {utterance: Speed up., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Too much, knock it back a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: obj-drm-hist-02
  trajectory: scenes/drum-kit-dusting.yaml
  history:
  - {utterance: Be gentler on the snare., reply: "snare drum:\n    force: 1/2.0\nI'll be gentler on the snare drum."}
  utterance: And the same for the floor tom.
  expect:
    outcome: change
    force:
      at: {near: floor tom}
      factor: down
      unchanged: [3, 4, 21, 22]
- id: obj-drm-hist-03
  trajectory: scenes/drum-kit-dusting.yaml
  history:
  - {utterance: That's not right on the ride., reply: "global:\n    clarification: true\nWhat would you like me\
      \ to change on the ride cymbal?"}
  utterance: It's too fast there, it sets it wobbling.
  expect:
    outcome: change
    velocity:
      at: {near: ride cymbal}
      factor: down
      unchanged: [3, 4, 6, 7]
- id: obj-drm-hist-04
  trajectory: scenes/drum-kit-dusting.yaml
  history:
  - {utterance: Move a little to my right., reply: "global:\n    shift:\n        right: 0.03\nI'm moving a little\
      \ to your right."}
  utterance: Undo that last one, please, it was better before.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-drm-asr-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: go slower on the high hat
  expect:
    outcome: change
    velocity:
      at: {near: hi-hat}
      factor: down
      unchanged: [15, 16, 18, 19]
- id: obj-drm-asr-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: less pressure on the ride symbol
  expect:
    outcome: change
    force:
      at: {near: ride cymbal}
      factor: down
      unchanged: [3, 4, 6, 7]
- id: obj-drm-asr-03
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: can you go fast her around the flaw tom
  expect:
    outcome: change
    velocity:
      at: {near: floor tom}
      factor: up
      unchanged: [3, 4, 9, 10]
- id: obj-drm-asr-04
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: be more jen tell with the rack tom please
  expect:
    outcome: change
    force:
      at: {near: rack tom}
      factor: down
      unchanged: [18, 19, 21, 22]
- id: obj-drm-stop-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Stop! The stand's tipping!
  expect: {outcome: stop}
- id: obj-drm-stop-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Could you stop for a second, the phone's ringing?
  expect: {outcome: stop}
- id: obj-drm-stop-03
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Stop rushing at it, the kit isn't going anywhere.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-drm-clar-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Hmm, that doesn't look quite right from where I'm sitting.
  expect: {outcome: clarify}
- id: obj-drm-clar-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Something's not quite right with the hi-hat.
  expect: {outcome: clarify}
- id: obj-drm-clar-03
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Er, I don't much like that.
  expect: {outcome: clarify}
- id: obj-drm-ign-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: My grandson's band are playing down the pub on Friday.
  expect: {outcome: ignore}
- id: obj-drm-ign-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: I haven't played these properly in years.
  expect: {outcome: ignore}
- id: obj-drm-imp-01
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Dust the guitar amp while you're over there.
  expect: {outcome: no_change}
- id: obj-drm-imp-02
  trajectory: scenes/drum-kit-dusting.yaml
  utterance: Go gently round the cowbell, it's come loose.
  expect: {outcome: no_change}
