# cases/heldout63: held-back set, never tune on it (see README.md)
cases:
- id: obj-gct-vel-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: Could you get a shift on? We open the doors at nine.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-gct-vel-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: Steady on, that's a touch quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: obj-gct-vel-03
  trajectory: scenes/garden-centre-till.yaml
  utterance: Go dead slow past the charity tin, it's full of coppers and it topples over.
  expect:
    outcome: change
    velocity:
      at: {near: charity tin}
      factor: down
      unchanged: [3, 7, 13, 17]
- id: obj-gct-vel-04
  trajectory: scenes/garden-centre-till.yaml
  utterance: No need to creep round the seed packets, you can go quicker there.
  expect:
    outcome: change
    velocity:
      at: {near: seed packet stand}
      factor: up
      unchanged: [3, 5, 7, 9]
- id: obj-gct-frc-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: Give it a proper scrub, there's dried compost everywhere.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-gct-frc-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: Crikey, you're leaning on it far too hard, it's only laminate.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-gct-frc-03
  trajectory: scenes/garden-centre-till.yaml
  utterance: Bit more elbow grease round the card machine, it's all sticky from the lollies.
  expect:
    outcome: change
    force:
      at: {near: card machine}
      factor: up
      unchanged: [3, 12, 13, 15]
- id: obj-gct-pos-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: Get right in by the barcode scanner, the muck's built up against it.
  expect:
    outcome: change
    position:
      at: {near: barcode scanner}
      toward: barcode scanner
- id: obj-gct-pos-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: Keep well clear of the potted herbs, I don't want soil flicked all over.
  expect:
    outcome: change
    position:
      at: {near: potted herbs}
      away_from: potted herbs
- id: obj-gct-pos-03
  trajectory: scenes/garden-centre-till.yaml
  utterance: Shift the whole lot a couple of inches to the left.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-gct-pos-04
  trajectory: scenes/garden-centre-till.yaml
  utterance: There's a tidemark along the far edge you keep missing, stretch a bit further forward.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-gct-pos-05
  trajectory: scenes/garden-centre-till.yaml
  utterance: Bit more over to the right, duck.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-gct-pos-06
  trajectory: scenes/garden-centre-till.yaml
  utterance: Come back towards me a little, you're almost off the far side.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-gct-stage-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: When you're done and heading off, don't dawdle.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [5, 7, 9, 11, 13, 15]
- id: obj-gct-stage-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: Come in slower at the start, you made me jump out of my skin.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [6, 8, 10, 12, 14]
- id: obj-gct-multi-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: Slow down a bit and press harder, it's not shifting.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
    force: {at: all, factor: up}
- id: obj-gct-multi-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: Speed up overall, but go lighter on the receipt printer, the paper jams if it's jolted.
  expect:
    outcome: change
    velocity:
      at: [3, 5, 10, 13]
      factor: up
    force:
      at: {near: receipt printer}
      factor: down
      unchanged: [3, 5, 10, 13]
- id: obj-gct-multi-03
  trajectory: scenes/garden-centre-till.yaml
  utterance: Scoot left a touch and ease off the pressure while you're at it.
  expect:
    outcome: change
    position: {at: all, direction: left}
    force: {at: all, factor: down}
- id: obj-gct-hist-01
  trajectory: scenes/garden-centre-till.yaml
  history:
  - utterance: Slow down near the card machine.
    reply: "card machine:\n    velocity: 1/2.0\nI'm slowing down near the card machine."
  utterance: Even slower there, if you would.
  expect:
    outcome: change
    velocity:
      at: {near: card machine}
      factor: down
      unchanged: [3, 13, 17]
- id: obj-gct-hist-02
  trajectory: scenes/garden-centre-till.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Ooh no, that's too much welly, go back to how you had it.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.65]
- id: obj-gct-hist-03
  trajectory: scenes/garden-centre-till.yaml
  history:
  - utterance: Keep away from the barcode scanner.
    reply: "barcode scanner:\n    attract: 1/2.0\nI'm keeping further from the barcode scanner."
  utterance: No, sorry, I meant the receipt printer.
  expect:
    outcome: change
    position:
      at: {near: receipt printer}
      away_from: receipt printer
- id: obj-gct-hist-04
  trajectory: scenes/garden-centre-till.yaml
  history:
  - utterance: Hmm, it's not right by the seed packets.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the seed packet stand?"
  utterance: You keep nudging it, give it a bit more room.
  expect:
    outcome: change
    position:
      at: {near: seed packet stand}
      away_from: seed packet stand
- id: obj-gct-asr-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: go slower round the bark code scanner
  expect:
    outcome: change
    velocity:
      at: {near: barcode scanner}
      factor: down
      unchanged: [3, 5, 7, 17]
- id: obj-gct-asr-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: press harder by the recede printer there's a coffee ring
  expect:
    outcome: change
    force:
      at: {near: receipt printer}
      factor: up
      unchanged: [3, 5, 10, 13]
- id: obj-gct-asr-03
  trajectory: scenes/garden-centre-till.yaml
  utterance: get closer to the charity tim there's glitter all round it
  expect:
    outcome: change
    position:
      at: {near: charity tin}
      toward: charity tin
- id: obj-gct-asr-04
  trajectory: scenes/garden-centre-till.yaml
  utterance: can you be a bit gentle are with it
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-gct-stop-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: Stop! There's a customer waiting.
  expect: {outcome: stop}
- id: obj-gct-stop-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: Right, that'll do for the counter, please stop now.
  expect: {outcome: stop}
- id: obj-gct-stop-03
  trajectory: scenes/garden-centre-till.yaml
  utterance: Stop going so near the charity tin, you'll have it over.
  expect:
    outcome: change
    position:
      at: {near: charity tin}
      away_from: charity tin
- id: obj-gct-clar-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: Hmm, no, that's not how Maureen does it.
  expect: {outcome: clarify}
- id: obj-gct-clar-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: Something's not right near the receipt printer.
  expect: {outcome: clarify}
- id: obj-gct-clar-03
  trajectory: scenes/garden-centre-till.yaml
  utterance: Ooh, now I'm not sure I like that at all, duck.
  expect: {outcome: clarify}
- id: obj-gct-ign-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: Sharon, can you fetch another box of carrier bags from the stockroom?
  expect: {outcome: ignore}
- id: obj-gct-ign-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: The bedding plants have been flying out the door this week.
  expect: {outcome: ignore}
- id: obj-gct-imp-01
  trajectory: scenes/garden-centre-till.yaml
  utterance: Give the hanging baskets a wipe while you're at it.
  expect: {outcome: no_change}
- id: obj-gct-imp-02
  trajectory: scenes/garden-centre-till.yaml
  utterance: Slow down near the pen pot.
  expect: {outcome: no_change}
