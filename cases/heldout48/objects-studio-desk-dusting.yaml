# cases/heldout48: held-back set, never tune on it (see README.md)
cases:
- id: obj-mix-vel-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Could you get a move on? I've got a session booked in at two.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-mix-vel-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Could you drop the pace by roughly a third? It's kicking the dust up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.72]
- id: obj-mix-vel-03
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Take it really slowly around the faders, they're fiddly little things.
  expect:
    outcome: change
    velocity:
      at: {near: faders}
      factor: down
      unchanged: [3, 4, 19, 20, 24, 25, 26]
- id: obj-mix-vel-04
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: You can whizz along by the drum machine, there's nothing delicate over there.
  expect:
    outcome: change
    velocity:
      at: {near: drum machine}
      factor: up
      unchanged: [6, 7, 8, 12, 13, 24, 25, 26]
- id: obj-mix-frc-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: You're barely touching it, the dust is just sitting there.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-mix-frc-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Be much lighter on the patch bay, those leads pull out if you look at them.
  expect:
    outcome: change
    force:
      at: {near: patch bay}
      factor: down
      unchanged: [3, 4, 5, 10, 11, 17, 18, 19]
- id: obj-mix-frc-03
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: A shade less pressure across the whole desk, please.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-mix-pos-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Get in closer to the faders, there's fluff down between them.
  expect:
    outcome: change
    position:
      at: {near: faders}
      toward: faders
- id: obj-mix-pos-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Could you go nearer the mic? That bit's filthy.
  expect:
    outcome: change
    position:
      at: {near: talkback mic}
      toward: talkback mic
- id: obj-mix-pos-03
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Give the headphones a wide berth, they're not mine.
  expect:
    outcome: change
    position:
      at: {near: headphones}
      away_from: headphones
- id: obj-mix-pos-04
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Shuffle over to the left a little.
  expect:
    outcome: change
    position:
      at: &id001 [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
      direction: left
- id: obj-mix-pos-05
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: You're missing the far edge, reach a bit further forward.
  expect:
    outcome: change
    position:
      at: *id001
      direction: forward
- id: obj-mix-pos-06
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Lift up a bit as you go over the faders.
  expect:
    outcome: change
    position:
      at: {near: faders}
      direction: up
- id: obj-mix-stage-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Once you've done the desk, feel free to zip back a lot quicker.
  expect:
    outcome: change
    velocity:
      at: [27, 28]
      factor: up
      unchanged: &id002 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]
- id: obj-mix-stage-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: When you first swing in over the desk, come in a lot slower, it gave me a fright.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id002
- id: obj-mix-multi-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Slower and a fair bit gentler, please.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-mix-multi-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Slow right down at the talkback mic, and press harder everywhere.
  expect:
    outcome: change
    velocity:
      at: {near: talkback mic}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 24, 25, 26]
    force: {at: all, factor: up}
- id: obj-mix-multi-03
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Speed it up, and steer clear of the master volume, I've got my levels set.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: master volume knob}
      away_from: master volume knob
- id: obj-mix-hist-01
  trajectory: scenes/studio-desk-dusting.yaml
  history:
  - {utterance: Pick up the pace., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Could you go a little quicker still?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-mix-hist-02
  trajectory: scenes/studio-desk-dusting.yaml
  history:
  - {utterance: Press harder on the desk., reply: "global:\n    force: 2.0\nI'm pressing twice as hard."}
  utterance: Mm, no, go back to the pressure you had before.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.65]
- id: obj-mix-hist-03
  trajectory: scenes/studio-desk-dusting.yaml
  history:
  - {utterance: Shift a bit to the left., reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."}
  utterance: No, wrong direction, the other side.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-mix-hist-04
  trajectory: scenes/studio-desk-dusting.yaml
  history:
  - {utterance: It's not right around the patch bay., reply: "global:\n    clarification: true\nWhat would you like me to change around the patch bay?"}
  utterance: You're going over it too fast.
  expect:
    outcome: change
    velocity:
      at: {near: patch bay}
      factor: down
      unchanged: [3, 4, 5, 10, 11, 17, 18, 19]
- id: obj-mix-asr-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: slow down by the fighters
  expect:
    outcome: change
    velocity:
      at: {near: faders}
      factor: down
      unchanged: [3, 4, 19, 20, 24, 25, 26]
- id: obj-mix-asr-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: press a bit hard or please
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-mix-asr-03
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: get closer to the talk back Mike
  expect:
    outcome: change
    position:
      at: {near: talkback mic}
      toward: talkback mic
- id: obj-mix-asr-04
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: go fast or when you head back
  expect:
    outcome: change
    velocity:
      at: [27, 28]
      factor: up
      unchanged: *id002
- id: obj-mix-stop-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Stop! Stop, there's a cable caught.
  expect: {outcome: stop}
- id: obj-mix-stop-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Okay, that's plenty, stop now thanks.
  expect: {outcome: stop}
- id: obj-mix-stop-03
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Stop rushing about, it isn't a race.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-mix-clar-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Hmm, I'm not convinced by that.
  expect: {outcome: clarify}
- id: obj-mix-clar-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: That's not how I'd do it near the drum machine.
  expect: {outcome: clarify}
- id: obj-mix-clar-03
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Eh, something's off with that.
  expect: {outcome: clarify}
- id: obj-mix-ign-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: This mix is sounding lovely, by the way.
  expect: {outcome: ignore}
- id: obj-mix-ign-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Dave, can you grab the spare XLR from the cupboard?
  expect: {outcome: ignore}
- id: obj-mix-imp-01
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Slow down around the keyboard.
  expect: {outcome: no_change}
- id: obj-mix-imp-02
  trajectory: scenes/studio-desk-dusting.yaml
  utterance: Be gentle with the guitar amp when you get to it.
  expect: {outcome: no_change}
