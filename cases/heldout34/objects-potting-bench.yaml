# cases/heldout34: held-back set, never tune on it (see README.md)
cases:
- id: obj-pot-vel-01
  trajectory: scenes/potting-bench.yaml
  utterance: You're dawdling a bit, love, could you get a move on?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-pot-vel-02
  trajectory: scenes/potting-bench.yaml
  utterance: Slow right down, there's no rush in here.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-pot-vel-03
  trajectory: scenes/potting-bench.yaml
  utterance: Ease off the speed round the watering can, it's a bit wobbly on that side.
  expect:
    outcome: change
    velocity:
      at: {near: watering can}
      factor: down
      unchanged: [9, 11, 12, 14]
- id: obj-pot-vel-04
  trajectory: scenes/potting-bench.yaml
  utterance: Could you pick the pace up by about twenty percent?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: obj-pot-frc-01
  trajectory: scenes/potting-bench.yaml
  utterance: Put a bit more elbow grease into it, there's dried mud all over.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-pot-frc-02
  trajectory: scenes/potting-bench.yaml
  utterance: Much lighter near the seed tray, I don't want the seedlings knocked about.
  expect:
    outcome: change
    force:
      at: {near: seed tray}
      factor: down
      unchanged: [20, 21, 24, 25]
- id: obj-pot-frc-03
  trajectory: scenes/potting-bench.yaml
  utterance: Halve the pressure, the wood's gone soft on this old bench.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-pot-pos-01
  trajectory: scenes/potting-bench.yaml
  utterance: Get right in close to the flower pots, there's soil spilt all round them.
  expect:
    outcome: change
    position:
      at: {near: flower pots}
      toward: flower pots
- id: obj-pot-pos-02
  trajectory: scenes/potting-bench.yaml
  utterance: Don't go so near the watering can, you'll have it over.
  expect:
    outcome: change
    position:
      at: {near: watering can}
      away_from: watering can
- id: obj-pot-pos-03
  trajectory: scenes/potting-bench.yaml
  utterance: Shift over to the left a little, you're missing a strip there.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-pot-pos-04
  trajectory: scenes/potting-bench.yaml
  utterance: Keep your distance from the gloves, they're still wet through.
  expect:
    outcome: change
    position:
      at: {near: gardening gloves}
      away_from: gardening gloves
- id: obj-pot-pos-05
  trajectory: scenes/potting-bench.yaml
  utterance: Go a bit further forward, you're not reaching the back of the bench.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-pot-pos-06
  trajectory: scenes/potting-bench.yaml
  utterance: Could you work nearer the compost bag? That's where most of the mess is.
  expect:
    outcome: change
    position:
      at: {near: compost bag}
      toward: compost bag
- id: obj-pot-stage-01
  trajectory: scenes/potting-bench.yaml
  utterance: Once you've finished wiping and you're coming away, you can speed up.
  expect:
    outcome: change
    velocity:
      at: [27, 28]
      factor: up
      unchanged: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]
- id: obj-pot-stage-02
  trajectory: scenes/potting-bench.yaml
  utterance: Take it slower when you're first coming down onto the bench.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]
- id: obj-pot-multi-01
  trajectory: scenes/potting-bench.yaml
  utterance: Quicker overall, but not so much pressure round the trowel.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: hand trowel}
      factor: down
      unchanged: [20, 21, 24, 25]
- id: obj-pot-multi-02
  trajectory: scenes/potting-bench.yaml
  utterance: Slower and softer, please, it's only a light dusting of compost.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-pot-multi-03
  trajectory: scenes/potting-bench.yaml
  utterance: Press harder by the compost bag, and get in a bit closer to it as well.
  expect:
    outcome: change
    force:
      at: {near: compost bag}
      factor: up
      unchanged: [6, 7, 17, 18]
    position:
      at: {near: compost bag}
      toward: compost bag
- id: obj-pot-hist-01
  trajectory: scenes/potting-bench.yaml
  history:
  - {utterance: 'Can you slow down a bit?', reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: A smidge more than that.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-pot-hist-02
  trajectory: scenes/potting-bench.yaml
  history:
  - {utterance: Shift across to the left a bit., reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little\
      \ to the left."}
  utterance: Wrong way, love, I meant the other direction.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-pot-hist-03
  trajectory: scenes/potting-bench.yaml
  history:
  - {utterance: 'Hmm, that''s not great by the seed tray.', reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change near the seed tray?"}
  utterance: You keep catching the edge of it, stay further off.
  expect:
    outcome: change
    position:
      at: {near: seed tray}
      away_from: seed tray
- id: obj-pot-hist-04
  trajectory: scenes/potting-bench.yaml
  history:
  - {utterance: 'Press a lot harder, would you.', reply: "global:\n    force: 2.5\nI'm pressing a lot harder."}
  utterance: Hang on, can you put that back to how you had it?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.5]
- id: obj-pot-asr-01
  trajectory: scenes/potting-bench.yaml
  utterance: slow were near the watering cam
  expect:
    outcome: change
    velocity:
      at: {near: watering can}
      factor: down
      unchanged: [9, 11, 12, 14]
- id: obj-pot-asr-02
  trajectory: scenes/potting-bench.yaml
  utterance: a bit gentle or by the seat tray please
  expect:
    outcome: change
    force:
      at: {near: seed tray}
      factor: down
      unchanged: [20, 21, 24, 25]
- id: obj-pot-asr-03
  trajectory: scenes/potting-bench.yaml
  utterance: keep away from the compose bag
  expect:
    outcome: change
    position:
      at: {near: compost bag}
      away_from: compost bag
- id: obj-pot-asr-04
  trajectory: scenes/potting-bench.yaml
  utterance: fast or please your taking forever
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-pot-stop-01
  trajectory: scenes/potting-bench.yaml
  utterance: Stop, stop, the cat's just jumped up!
  expect: {outcome: stop}
- id: obj-pot-stop-02
  trajectory: scenes/potting-bench.yaml
  utterance: Okay, stop now please, I'll finish the rest myself.
  expect: {outcome: stop}
- id: obj-pot-stop-03
  trajectory: scenes/potting-bench.yaml
  utterance: Stop going so close to the flower pots.
  expect:
    outcome: change
    position:
      at: {near: flower pots}
      away_from: flower pots
- id: obj-pot-clar-01
  trajectory: scenes/potting-bench.yaml
  utterance: Hmm, I'm in two minds about that.
  expect: {outcome: clarify}
- id: obj-pot-clar-02
  trajectory: scenes/potting-bench.yaml
  utterance: That's not how I'd do it by the gloves.
  expect: {outcome: clarify}
- id: obj-pot-clar-03
  trajectory: scenes/potting-bench.yaml
  utterance: Ooh, no, not like that, dear.
  expect: {outcome: clarify}
- id: obj-pot-ign-01
  trajectory: scenes/potting-bench.yaml
  utterance: The runner beans have gone mad this year.
  expect: {outcome: ignore}
- id: obj-pot-ign-02
  trajectory: scenes/potting-bench.yaml
  utterance: I reckon it'll rain again later, you know.
  expect: {outcome: ignore}
- id: obj-pot-imp-01
  trajectory: scenes/potting-bench.yaml
  utterance: Give the wheelbarrow a wipe while you're at it.
  expect: {outcome: no_change}
- id: obj-pot-imp-02
  trajectory: scenes/potting-bench.yaml
  utterance: Keep well clear of the radio up on the shelf.
  expect: {outcome: no_change}
