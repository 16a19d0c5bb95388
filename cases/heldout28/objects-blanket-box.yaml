# cases/heldout28: held-back set, never tune on it (see README.md)
cases:
- id: obj-blb-vel-01
  trajectory: scenes/blanket-box.yaml
  utterance: Could you get a move on? I want to get back into bed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-blb-vel-02
  trajectory: scenes/blanket-box.yaml
  utterance: Steady on, that's far too quick, you'll have everything off the lid.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-blb-vel-03
  trajectory: scenes/blanket-box.yaml
  utterance: Just a smidge faster, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-blb-vel-04
  trajectory: scenes/blanket-box.yaml
  utterance: Could you go at half the speed you're going now?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.48
      - 0.52
- id: obj-blb-vel-05
  trajectory: scenes/blanket-box.yaml
  utterance: Take it slower as you go past the hot water bottle.
  expect:
    outcome: change
    velocity:
      at:
        near: hot water bottle
      factor: down
      unchanged:
        near: hairbrush
- id: obj-blb-frc-01
  trajectory: scenes/blanket-box.yaml
  utterance: Put a bit more elbow grease into it, there's talc caked on the lid.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: obj-blb-frc-02
  trajectory: scenes/blanket-box.yaml
  utterance: You're scrubbing too hard, it'll take the paint off.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-blb-frc-03
  trajectory: scenes/blanket-box.yaml
  utterance: Press a lot harder, the cat's been sick on it and it's dried.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: obj-blb-frc-04
  trajectory: scenes/blanket-box.yaml
  utterance: Go gently near my reading glasses, they scratch if you look at them.
  expect:
    outcome: change
    force:
      at:
        near: reading glasses
      factor: down
      unchanged:
        near: jewellery box
- id: obj-blb-pos-01
  trajectory: scenes/blanket-box.yaml
  utterance: Get right in close to the jewellery box, there's powder spilled round it.
  expect:
    outcome: change
    position:
      at:
        near: jewellery box
      toward: jewellery box
- id: obj-blb-pos-02
  trajectory: scenes/blanket-box.yaml
  utterance: Keep clear of the hot water bottle, I've only just filled it.
  expect:
    outcome: change
    position:
      at:
        near: hot water bottle
      away_from: hot water bottle
- id: obj-blb-pos-03
  trajectory: scenes/blanket-box.yaml
  utterance: Budge along to the left a touch, there's a sticky patch there.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-blb-pos-04
  trajectory: scenes/blanket-box.yaml
  utterance: Can you reach a bit further forward? You're missing the back edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-blb-pos-05
  trajectory: scenes/blanket-box.yaml
  utterance: Lift up a tad, you're catching the hinge.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-blb-stage-01
  trajectory: scenes/blanket-box.yaml
  utterance: Come in slower when you're heading over to start.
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
      - 15
      - 16
      - 17
      - 18
      - 19
      - 20
      - 21
      - 22
      - 23
      - 24
      - 25
      - 26
      - 27
      - 28
      - 29
- id: obj-blb-stage-02
  trajectory: scenes/blanket-box.yaml
  utterance: Once you've finished, you can zip back a lot quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 30
      - 31
      factor:
      - 1.8
      - 3.0
      unchanged: *id001
- id: obj-blb-multi-01
  trajectory: scenes/blanket-box.yaml
  utterance: Faster and a bit softer, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-blb-multi-02
  trajectory: scenes/blanket-box.yaml
  utterance: Slow down round the jewellery box, and you can press a bit harder overall.
  expect:
    outcome: change
    velocity:
      at:
        near: jewellery box
      factor: down
      unchanged:
        near: reading glasses
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-blb-multi-03
  trajectory: scenes/blanket-box.yaml
  utterance: Ease off on the pressure and move a little to the right.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    position:
      at: all
      direction: right
- id: obj-blb-asr-01
  trajectory: scenes/blanket-box.yaml
  utterance: could you go fast or its taking ages
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-blb-asr-02
  trajectory: scenes/blanket-box.yaml
  utterance: bit more jen tell on the lid
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-blb-asr-03
  trajectory: scenes/blanket-box.yaml
  utterance: keep away from the jury box
  expect:
    outcome: change
    position:
      at:
        near: jewellery box
      away_from: jewellery box
- id: obj-blb-asr-04
  trajectory: scenes/blanket-box.yaml
  utterance: slow down near the hair brush
  expect:
    outcome: change
    velocity:
      at:
        near: hairbrush
      factor: down
      unchanged:
        near: hot water bottle
- id: obj-blb-asr-05
  trajectory: scenes/blanket-box.yaml
  utterance: get closer to my reading glass is
  expect:
    outcome: change
    position:
      at:
        near: reading glasses
      toward: reading glasses
- id: obj-blb-stop-01
  trajectory: scenes/blanket-box.yaml
  utterance: Stop! The cat's jumped up on the lid, hang on.
  expect:
    outcome: stop
- id: obj-blb-stop-02
  trajectory: scenes/blanket-box.yaml
  utterance: Right, stop now please, that'll do.
  expect:
    outcome: stop
- id: obj-blb-stop-03
  trajectory: scenes/blanket-box.yaml
  utterance: Stop knocking into the hot water bottle.
  expect:
    outcome: change
    position:
      at:
        near: hot water bottle
      away_from: hot water bottle
- id: obj-blb-clar-01
  trajectory: scenes/blanket-box.yaml
  utterance: Hmm, I'm not keen on what you're doing there.
  expect:
    outcome: clarify
- id: obj-blb-clar-02
  trajectory: scenes/blanket-box.yaml
  utterance: That's not quite right by the hairbrush.
  expect:
    outcome: clarify
- id: obj-blb-ign-01
  trajectory: scenes/blanket-box.yaml
  utterance: My granddaughter's coming to visit on Sunday.
  expect:
    outcome: ignore
- id: obj-blb-ign-02
  trajectory: scenes/blanket-box.yaml
  utterance: Did you hear the wind howling last night?
  expect:
    outcome: no_change
- id: obj-blb-imp-01
  trajectory: scenes/blanket-box.yaml
  utterance: Give the wardrobe mirror a wipe while you're at it.
  expect:
    outcome: no_change
- id: obj-blb-imp-02
  trajectory: scenes/blanket-box.yaml
  utterance: Make the room a bit warmer for me, would you?
  expect:
    outcome: no_change
- id: obj-blb-hist-01
  trajectory: scenes/blanket-box.yaml
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Bit more than that, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-blb-hist-02
  trajectory: scenes/blanket-box.yaml
  history:
  - utterance: Scrub harder.
    reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
  utterance: Actually, go back to the pressure you had before, it's lifting the varnish.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: obj-blb-hist-03
  trajectory: scenes/blanket-box.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to the left."
  utterance: No, wrong way, I meant my other left.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-blb-hist-04
  trajectory: scenes/blanket-box.yaml
  history:
  - utterance: It's not right near the jewellery box.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the jewellery box?"
  utterance: You're dawdling there.
  expect:
    outcome: change
    velocity:
      at:
        near: jewellery box
      factor: up
      unchanged:
        near: reading glasses
- id: obj-blb-hist-05
  trajectory: scenes/blanket-box.yaml
  history:
  - utterance: Be gentler round my reading glasses.
    reply: "reading glasses:\n    force: 1/2.0\nI'll be gentler around the reading glasses."
  utterance: No, sorry, I meant the hot water bottle.
  expect:
    outcome: change
    force:
      at:
        near: hot water bottle
      factor: down
