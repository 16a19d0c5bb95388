# cases/heldout33: held-back set, never tune on it (see README.md)
cases:
- id: obj-sco-vel-01
  trajectory: scenes/self-checkout.yaml
  utterance: Could you slow down a bit? I can't follow what you're doing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-sco-vel-02
  trajectory: scenes/self-checkout.yaml
  utterance: You can get a shift on, we open in ten minutes.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-sco-vel-03
  trajectory: scenes/self-checkout.yaml
  utterance: Go slower when you're doing the card reader.
  expect:
    outcome: change
    velocity:
      at:
        near: card reader
      factor: down
      unchanged:
        near: bagging area
- id: obj-sco-vel-04
  trajectory: scenes/self-checkout.yaml
  utterance: Speed up by about a quarter, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.35]
- id: obj-sco-frc-01
  trajectory: scenes/self-checkout.yaml
  utterance: Put a bit more elbow grease into the scanner glass, it's all smeared.
  expect:
    outcome: change
    force:
      at:
        near: barcode scanner
      factor: up
      unchanged:
        near: touch screen
- id: obj-sco-frc-02
  trajectory: scenes/self-checkout.yaml
  utterance: Far too much pressure, you'll scratch the plastic.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-sco-frc-03
  trajectory: scenes/self-checkout.yaml
  utterance: Just a little lighter on the touch screen, please.
  expect:
    outcome: change
    force:
      at:
        near: touch screen
      factor: down
      unchanged:
        near: bagging area
- id: obj-sco-pos-01
  trajectory: scenes/self-checkout.yaml
  utterance: Get in closer to the coin slot, there's gunk round the edge.
  expect:
    outcome: change
    position:
      at:
        near: coin slot
      toward: coin slot
- id: obj-sco-pos-02
  trajectory: scenes/self-checkout.yaml
  utterance: Keep well away from the card reader, the sticker's peeling.
  expect:
    outcome: change
    position:
      at:
        near: card reader
      away_from: card reader
- id: obj-sco-pos-03
  trajectory: scenes/self-checkout.yaml
  utterance: Can you go a smidge more to the left?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-sco-pos-04
  trajectory: scenes/self-checkout.yaml
  utterance: Reach in a bit further forward, you're missing the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-sco-pos-05
  trajectory: scenes/self-checkout.yaml
  utterance: Bit lower, you're not reaching the bottom edge.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-sco-pos-06
  trajectory: scenes/self-checkout.yaml
  utterance: Not so near the receipt printer, the paper keeps snagging.
  expect:
    outcome: change
    position:
      at:
        near: receipt printer
      away_from: receipt printer
- id: obj-sco-stage-01
  trajectory: scenes/self-checkout.yaml
  utterance: When you're heading off afterwards you can go quicker.
  expect:
    outcome: change
    velocity:
      at: [22, 23]
      factor: up
      unchanged: &id001 [3, 4, 5, 9, 10, 11, 13, 14, 15]
- id: obj-sco-stage-02
  trajectory: scenes/self-checkout.yaml
  utterance: Ease in slower when you first come over to the till, you startled me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: obj-sco-multi-01
  trajectory: scenes/self-checkout.yaml
  utterance: Slow down and don't press as hard.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-sco-multi-02
  trajectory: scenes/self-checkout.yaml
  utterance: Quicker overall, but don't press so hard on the screen.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: touch screen
      factor: down
      unchanged:
        near: bagging area
- id: obj-sco-multi-03
  trajectory: scenes/self-checkout.yaml
  utterance: Scrub the bagging area harder, and keep your distance from the printer.
  expect:
    outcome: change
    force:
      at:
        near: bagging area
      factor: up
      unchanged:
        near: touch screen
    position:
      at:
        near: receipt printer
      away_from: receipt printer
- id: obj-sco-hist-01
  trajectory: scenes/self-checkout.yaml
  history:
  - utterance: Go a bit faster, would you?
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Go on, nudge it up a little bit more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-sco-hist-02
  trajectory: scenes/self-checkout.yaml
  history:
  - utterance: Press harder on the card reader.
    reply: "card reader:\n    force: 2.0\nI'm pressing harder on the card reader."
  utterance: Actually scrap that, put it back how it was.
  expect:
    outcome: change
    force:
      at:
        near: card reader
      factor: down
      unchanged:
        near: bagging area
- id: obj-sco-hist-03
  trajectory: scenes/self-checkout.yaml
  history:
  - utterance: Move over to the left a bit.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
  utterance: Oh, wrong way, the other direction I meant.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-sco-hist-04
  trajectory: scenes/self-checkout.yaml
  history:
  - utterance: Something about that isn't right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's going too fast for me to keep an eye on it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-sco-asr-01
  trajectory: scenes/self-checkout.yaml
  utterance: slow down by the car reader
  expect:
    outcome: change
    velocity:
      at:
        near: card reader
      factor: down
      unchanged:
        near: bagging area
- id: obj-sco-asr-02
  trajectory: scenes/self-checkout.yaml
  utterance: press hard or on the bar code scanner
  expect:
    outcome: change
    force:
      at:
        near: barcode scanner
      factor: up
      unchanged:
        near: touch screen
- id: obj-sco-asr-03
  trajectory: scenes/self-checkout.yaml
  utterance: be more gentile with the touch screen
  expect:
    outcome: change
    force:
      at:
        near: touch screen
      factor: down
      unchanged:
        near: bagging area
- id: obj-sco-asr-04
  trajectory: scenes/self-checkout.yaml
  utterance: move a way from the recede printer
  expect:
    outcome: change
    position:
      at:
        near: receipt printer
      away_from: receipt printer
- id: obj-sco-stop-01
  trajectory: scenes/self-checkout.yaml
  utterance: Stop, stop, there's someone waiting to use it.
  expect:
    outcome: stop
- id: obj-sco-stop-02
  trajectory: scenes/self-checkout.yaml
  utterance: Please stop now, the doors are opening.
  expect:
    outcome: stop
- id: obj-sco-stop-03
  trajectory: scenes/self-checkout.yaml
  utterance: Stop scrubbing the scanner so hard.
  expect:
    outcome: change
    force:
      at:
        near: barcode scanner
      factor: down
      unchanged:
        near: touch screen
- id: obj-sco-clar-01
  trajectory: scenes/self-checkout.yaml
  utterance: Hmm, I'm not sure about how that's going.
  expect:
    outcome: clarify
- id: obj-sco-clar-02
  trajectory: scenes/self-checkout.yaml
  utterance: That's not quite what I had in mind for the card reader.
  expect:
    outcome: clarify
- id: obj-sco-clar-03
  trajectory: scenes/self-checkout.yaml
  utterance: Ooh, no, I don't like the look of that.
  expect:
    outcome: clarify
- id: obj-sco-ign-01
  trajectory: scenes/self-checkout.yaml
  utterance: The queue was right out the door yesterday.
  expect:
    outcome: ignore
- id: obj-sco-ign-02
  trajectory: scenes/self-checkout.yaml
  utterance: Have you seen my lanyard anywhere?
  expect:
    outcome: no_change
- id: obj-sco-imp-01
  trajectory: scenes/self-checkout.yaml
  utterance: Give the conveyor belt a going over as well.
  expect:
    outcome: no_change
- id: obj-sco-imp-02
  trajectory: scenes/self-checkout.yaml
  utterance: Go gentler round the security gate.
  expect:
    outcome: no_change
