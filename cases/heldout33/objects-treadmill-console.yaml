# cases/heldout33: held-back set, never tune on it (see README.md)
cases:
- id: obj-trd-vel-01
  trajectory: scenes/treadmill-console.yaml
  utterance: That's a bit too slow, you can speed it up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-trd-vel-02
  trajectory: scenes/treadmill-console.yaml
  utterance: Way too fast, I'd like to see how you do it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-trd-vel-03
  trajectory: scenes/treadmill-console.yaml
  utterance: Go a bit quicker over the cup holder, there's nothing delicate there.
  expect:
    outcome: change
    velocity:
      at:
        near: cup holder
      factor: up
      unchanged:
        near: speed buttons
- id: obj-trd-vel-04
  trajectory: scenes/treadmill-console.yaml
  utterance: Could you halve your speed for me?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-trd-frc-01
  trajectory: scenes/treadmill-console.yaml
  utterance: The grips are filthy, give them a proper firm scrub.
  expect:
    outcome: change
    force:
      at:
        near: heart rate grips
      factor: up
      unchanged:
        near: speed buttons
- id: obj-trd-frc-02
  trajectory: scenes/treadmill-console.yaml
  utterance: Gentler on the buttons, you'll push them in.
  expect:
    outcome: change
    force:
      at: [6, 7, 15, 16]
      factor: down
      unchanged: [9, 10, 18, 19]
- id: obj-trd-frc-03
  trajectory: scenes/treadmill-console.yaml
  utterance: Could you press a touch harder all over? It's still tacky.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-trd-pos-01
  trajectory: scenes/treadmill-console.yaml
  utterance: Get in closer round the safety key, there's dust down the gap.
  expect:
    outcome: change
    position:
      at:
        near: safety key
      toward: safety key
- id: obj-trd-pos-02
  trajectory: scenes/treadmill-console.yaml
  utterance: Mind the fan, don't get so close to it.
  expect:
    outcome: change
    position:
      at:
        near: fan vent
      away_from: fan vent
- id: obj-trd-pos-03
  trajectory: scenes/treadmill-console.yaml
  utterance: You want to be a bit more over to the right.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-trd-pos-04
  trajectory: scenes/treadmill-console.yaml
  utterance: Come back towards me slightly.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-trd-pos-05
  trajectory: scenes/treadmill-console.yaml
  utterance: Go a little higher, you keep catching the trim.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-trd-pos-06
  trajectory: scenes/treadmill-console.yaml
  utterance: Nearer the cup holders, please, there's a sticky ring in them.
  expect:
    outcome: change
    position:
      at:
        near: cup holder
      toward: cup holder
- id: obj-trd-stage-01
  trajectory: scenes/treadmill-console.yaml
  utterance: On your way back to the dock, ease off the speed.
  expect:
    outcome: change
    velocity:
      at: [20, 21]
      factor: down
      unchanged: &id001 [3, 4, 6, 7, 9, 10, 12, 13, 15, 16, 18, 19]
- id: obj-trd-stage-02
  trajectory: scenes/treadmill-console.yaml
  utterance: Whizz in quicker at the start, it's the wiping I care about.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: *id001
- id: obj-trd-multi-01
  trajectory: scenes/treadmill-console.yaml
  utterance: Faster and harder, it's only a bit of dried sweat.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-trd-multi-02
  trajectory: scenes/treadmill-console.yaml
  utterance: Slow down near the fan vent and go lighter on the safety key.
  expect:
    outcome: change
    velocity:
      at:
        near: fan vent
      factor: down
      unchanged:
        near: safety key
    force:
      at:
        near: safety key
      factor: down
      unchanged:
        near: fan vent
- id: obj-trd-multi-03
  trajectory: scenes/treadmill-console.yaml
  utterance: Go a bit higher and a bit slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at: all
      direction: up
- id: obj-trd-hist-01
  trajectory: scenes/treadmill-console.yaml
  history:
  - utterance: Press harder on the grips.
    reply: "heart rate grips:\n    force: 2.0\nI'm pressing harder on the grips."
  utterance: Give them even more welly than that.
  expect:
    outcome: change
    force:
      at:
        near: heart rate grips
      factor: up
      unchanged:
        near: speed buttons
- id: obj-trd-hist-02
  trajectory: scenes/treadmill-console.yaml
  history:
  - utterance: Slow down a lot.
    reply: "global:\n    velocity: 1/3.0\nI'm slowing right down."
  utterance: Hmm, that's overdoing it, meet me halfway.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.2, 2.5]
- id: obj-trd-hist-03
  trajectory: scenes/treadmill-console.yaml
  history:
  - utterance: Closer to the incline buttons.
    reply: "incline buttons:\n    attract: 2.0\nI'm moving closer to the incline buttons."
  utterance: Sorry, I meant the speed buttons.
  expect:
    outcome: change
    position:
      at:
        near: speed buttons
      toward: speed buttons
- id: obj-trd-hist-04
  trajectory: scenes/treadmill-console.yaml
  history:
  - utterance: It feels a bit off, that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're leaning on it too much.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-trd-asr-01
  trajectory: scenes/treadmill-console.yaml
  utterance: slow down by the fan went
  expect:
    outcome: change
    velocity:
      at:
        near: fan vent
      factor: down
      unchanged:
        near: safety key
- id: obj-trd-asr-02
  trajectory: scenes/treadmill-console.yaml
  utterance: go gentle run the safety key
  expect:
    outcome: change
    force:
      at:
        near: safety key
      factor: down
      unchanged:
        near: fan vent
- id: obj-trd-asr-03
  trajectory: scenes/treadmill-console.yaml
  utterance: press harder on the heart rate grapes
  expect:
    outcome: change
    force:
      at:
        near: heart rate grips
      factor: up
      unchanged:
        near: speed buttons
- id: obj-trd-asr-04
  trajectory: scenes/treadmill-console.yaml
  utterance: slow her please your rushing it
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-trd-stop-01
  trajectory: scenes/treadmill-console.yaml
  utterance: Stop! Someone's about to get on it.
  expect:
    outcome: stop
- id: obj-trd-stop-02
  trajectory: scenes/treadmill-console.yaml
  utterance: Stop what you're doing, the fire alarm's going.
  expect:
    outcome: stop
- id: obj-trd-stop-03
  trajectory: scenes/treadmill-console.yaml
  utterance: Stop going so close to the fan vent.
  expect:
    outcome: change
    position:
      at:
        near: fan vent
      away_from: fan vent
- id: obj-trd-clar-01
  trajectory: scenes/treadmill-console.yaml
  utterance: Eh, that looks a bit weird.
  expect:
    outcome: clarify
- id: obj-trd-clar-02
  trajectory: scenes/treadmill-console.yaml
  utterance: I'm not happy with how you're doing the incline buttons.
  expect:
    outcome: clarify
- id: obj-trd-clar-03
  trajectory: scenes/treadmill-console.yaml
  utterance: That's all wrong, that is.
  expect:
    outcome: clarify
- id: obj-trd-ign-01
  trajectory: scenes/treadmill-console.yaml
  utterance: My knees have been killing me since spin class.
  expect:
    outcome: ignore
- id: obj-trd-ign-02
  trajectory: scenes/treadmill-console.yaml
  utterance: Ben, can you grab the mop from the cupboard?
  expect:
    outcome: ignore
- id: obj-trd-imp-01
  trajectory: scenes/treadmill-console.yaml
  utterance: Wipe the running belt while you're at it.
  expect:
    outcome: no_change
- id: obj-trd-imp-02
  trajectory: scenes/treadmill-console.yaml
  utterance: Slow down round the TV screen.
  expect:
    outcome: no_change
