# cases/heldout53: held-back set, never tune on it (see README.md)
cases:
- id: obj-vnd-vel-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: You're dawdling a bit there, could you speed it up slightly?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-vnd-vel-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Go slower past the buttons, I don't want it selecting anything by accident.
  expect:
    outcome: change
    velocity:
      at:
        near: selection buttons
      factor: down
      unchanged:
        near: collection flap
- id: obj-vnd-vel-03
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Knock about thirty percent off the speed, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.67
      - 0.73
- id: obj-vnd-vel-04
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Whoa, that is way too quick with people walking past.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-vnd-frc-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Put a bit more elbow grease into it, the sticky fingerprints aren't coming off.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-vnd-frc-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Be really gentle on the display screen, those things scratch if you look at them.
  expect:
    outcome: change
    force:
      at:
        near: display screen
      factor: down
      unchanged:
        near: collection flap
- id: obj-vnd-frc-03
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Press twice as hard all over, the whole front is grimy.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.9
      - 2.1
- id: obj-vnd-pos-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Can you get in a bit closer to the coin slot? There's gunk all round it.
  expect:
    outcome: change
    position:
      at:
        near: coin slot
      toward: coin slot
- id: obj-vnd-pos-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Mind the card reader, you keep catching the edge of it, give it a wider berth.
  expect:
    outcome: change
    position:
      at:
        near: card reader
      away_from: card reader
- id: obj-vnd-pos-03
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Shift the whole thing a couple of centimetres to the left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-vnd-pos-04
  trajectory: scenes/vending-front-wipe.yaml
  utterance: You're a touch low, bring it up a little.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-vnd-pos-05
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Your pass along the bottom flap is too high, drop it down a bit.
  expect:
    outcome: change
    position:
      at:
        near: collection flap
      direction: down
- id: obj-vnd-pos-06
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Move over to the right a fraction, you're missing the edge of the panel.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-vnd-stage-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Could you get over to the machine a bit quicker at the start? It takes ages to get going.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: up
      unchanged:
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
- id: obj-vnd-stage-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: When you back away afterwards, do it slowly, there are people queuing behind.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      factor: down
      unchanged:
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
- id: obj-vnd-multi-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Slow down and ease off the pressure too.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-vnd-multi-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Speed up overall, but go softer on the card reader.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: card reader
      factor: down
      unchanged:
        near: display screen
- id: obj-vnd-multi-03
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Go slower by the coin slot and keep further off the change tray.
  expect:
    outcome: change
    velocity:
      at:
        near: coin slot
      factor: down
      unchanged:
        near: collection flap
    position:
      at:
        near: change tray
      away_from: change tray
- id: obj-vnd-hist-01
  trajectory: scenes/vending-front-wipe.yaml
  history:
  - utterance: Go a bit faster.
    reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
  utterance: Ooh, go on, a smidge more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.8
- id: obj-vnd-hist-02
  trajectory: scenes/vending-front-wipe.yaml
  history:
  - utterance: Press harder on the buttons.
    reply: "selection buttons:\n    force: 2.0\nI'm pressing harder on the buttons."
  utterance: Actually no, put that back the way it was.
  expect:
    outcome: change
    force:
      at:
        near: selection buttons
      factor: down
      unchanged:
        near: collection flap
- id: obj-vnd-hist-03
  trajectory: scenes/vending-front-wipe.yaml
  history:
  - utterance: Slow down around the coin slot.
    reply: "coin slot:\n    velocity: 1/2.0\nI'm slowing down around the coin slot."
  utterance: Sorry, not the coin slot, I meant the card reader.
  expect:
    outcome: change
    velocity:
      at:
        near: card reader
      factor: down
- id: obj-vnd-hist-04
  trajectory: scenes/vending-front-wipe.yaml
  history:
  - utterance: It's doing something odd near the flap.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the collection flap?"
  utterance: Just go slower there, that's all.
  expect:
    outcome: change
    velocity:
      at:
        near: collection flap
      factor: down
      unchanged:
        near: display screen
- id: obj-vnd-asr-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: slow down by the coins lot
  expect:
    outcome: change
    velocity:
      at:
        near: coin slot
      factor: down
      unchanged:
        near: collection flap
- id: obj-vnd-asr-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: can you press harder on the car reader
  expect:
    outcome: change
    force:
      at:
        near: card reader
      factor: up
      unchanged:
        near: collection flap
- id: obj-vnd-asr-03
  trajectory: scenes/vending-front-wipe.yaml
  utterance: keep a way from the chain tray please
  expect:
    outcome: change
    position:
      at:
        near: change tray
      away_from: change tray
- id: obj-vnd-asr-04
  trajectory: scenes/vending-front-wipe.yaml
  utterance: go light her on the collection flat
  expect:
    outcome: change
    force:
      at:
        near: collection flap
      factor: down
      unchanged:
        near: display screen
- id: obj-vnd-stop-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Stop! Somebody's trying to buy a drink.
  expect:
    outcome: stop
- id: obj-vnd-stop-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Lovely, that's clean enough now, please stop.
  expect:
    outcome: stop
- id: obj-vnd-stop-03
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Can you stop scrubbing the screen so hard?
  expect:
    outcome: change
    force:
      at:
        near: display screen
      factor: down
      unchanged:
        near: collection flap
- id: obj-vnd-clar-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Hmm, no, that's not quite what I was after.
  expect:
    outcome: clarify
- id: obj-vnd-clar-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: I'm not happy with what it's doing by the change tray.
  expect:
    outcome: clarify
- id: obj-vnd-clar-03
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Something about that looks off.
  expect:
    outcome: clarify
- id: obj-vnd-ign-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: These machines never have the crisps I actually want.
  expect:
    outcome: ignore
- id: obj-vnd-ign-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Did you see the email about the fire drill this afternoon?
  expect:
    outcome: no_change
- id: obj-vnd-imp-01
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Go a bit gentler round the bottle opener on the side.
  expect:
    outcome: no_change
- id: obj-vnd-imp-02
  trajectory: scenes/vending-front-wipe.yaml
  utterance: Keep well clear of the fire extinguisher, would you.
  expect:
    outcome: no_change
