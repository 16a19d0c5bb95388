# cases/heldout62: held-back set, never tune on it (see README.md)
cases:
- id: obj-icp-vel-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: We open in ten minutes, can you get a shift on with that?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-icp-vel-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Slow it down to about half the speed, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-icp-vel-03
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: No need to crawl past the tip jar, nothing's been spilt there.
  expect:
    outcome: change
    velocity:
      at: {near: tip jar}
      factor: up
- id: obj-icp-vel-04
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Take it just a tad slower, you're flicking drips about.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-icp-frc-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Give it a bit more welly, that counter's properly sticky.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-icp-frc-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Ease off the pressure near the napkin dispenser, it's only just been polished.
  expect:
    outcome: change
    force:
      at: {near: napkin dispenser}
      factor: down
      unchanged: [20, 22, 27, 29]
- id: obj-icp-frc-03
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Really scrub round the sauce bottles, there's dried toffee sauce all over.
  expect:
    outcome: change
    force:
      at: {near: sauce bottles}
      factor: up
      unchanged: [4, 8, 13, 15]
- id: obj-icp-pos-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Get right in next to the napkin dispenser, there's a ring of syrup at its base.
  expect:
    outcome: change
    position:
      at: {near: napkin dispenser}
      toward: napkin dispenser
- id: obj-icp-pos-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: You keep nudging the waffle cones, give them a wider berth.
  expect:
    outcome: change
    position:
      at: {near: waffle cone holder}
      away_from: waffle cone holder
- id: obj-icp-pos-03
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Scoot a little bit over to my left, would you?
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-icp-pos-04
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Reach a touch further forward, you're leaving a strip along the far edge.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-icp-pos-05
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Could you come down a smidge lower?
  expect:
    outcome: change
    position: {at: all, direction: down}
- id: obj-icp-pos-06
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Not so close to the till, the drawer pops open if you knock it.
  expect:
    outcome: change
    position:
      at: {near: till}
      away_from: till
- id: obj-icp-stage-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: When you've finished and you're pulling away, you can speed up.
  expect:
    outcome: change
    velocity:
      at: [31, 32]
      factor: up
      unchanged: [8, 13, 20, 27]
- id: obj-icp-stage-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Ease in slower when you first come over to the counter, you gave me a fright.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [8, 13, 20, 27]
- id: obj-icp-multi-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Slower and a bit gentler, please, the counter's only laminate.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-icp-multi-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Go a bit quicker overall, but steer clear of the sprinkle jars.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: sprinkle jars}
      away_from: sprinkle jars
- id: obj-icp-multi-03
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Round the till, go slower and press harder, there's a coffee ring there.
  expect:
    outcome: change
    velocity:
      at: {near: till}
      factor: down
      unchanged: [4, 8, 11, 13]
    force:
      at: {near: till}
      factor: up
      unchanged: [4, 8, 11, 13]
- id: obj-icp-hist-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  history:
  - {utterance: Go a little bit slower., reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: Go on, a touch more than that then.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-icp-hist-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  history:
  - {utterance: Move in closer to the tip jar., reply: "tip jar:\n    attract: 2.0\nI'm moving closer to the tip jar."}
  utterance: Hmm, actually, put that back how it was.
  expect:
    outcome: change
    position:
      at: {near: tip jar}
      away_from: tip jar
- id: obj-icp-hist-03
  trajectory: scenes/ice-cream-parlour-counter.yaml
  history:
  - {utterance: That's not right., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: You're going too fast for me to keep an eye on it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-icp-hist-04
  trajectory: scenes/ice-cream-parlour-counter.yaml
  history:
  - {utterance: Go easy near the sprinkle jars., reply: "sprinkle jars:\n    force: 1/2.0\nI'll be gentler near the sprinkle jars."}
  utterance: Sorry, no, I meant the sauce bottles.
  expect:
    outcome: change
    force:
      at: {near: sauce bottles}
      factor: down
- id: obj-icp-asr-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: keep away from the source bottles
  expect:
    outcome: change
    position:
      at: {near: sauce bottles}
      away_from: sauce bottles
- id: obj-icp-asr-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: little bit quick her please we've got a queue
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-icp-asr-03
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: gentle a round the napkin dispensary
  expect:
    outcome: change
    force:
      at: {near: napkin dispenser}
      factor: down
- id: obj-icp-asr-04
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: get closer to the waffle phone holder
  expect:
    outcome: change
    position:
      at: {near: waffle cone holder}
      toward: waffle cone holder
- id: obj-icp-stop-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Stop, there's a little one reaching over the counter!
  expect: {outcome: stop}
- id: obj-icp-stop-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Okay, stop now please, that'll do.
  expect: {outcome: stop}
- id: obj-icp-stop-03
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Stop dawdling around the sprinkles, they're clean.
  expect:
    outcome: change
    velocity:
      at: {near: sprinkle jars}
      factor: up
- id: obj-icp-clar-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Hmm, no, that's not what I had in mind for the counter.
  expect: {outcome: clarify}
- id: obj-icp-clar-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Something's a bit off around the till.
  expect: {outcome: clarify}
- id: obj-icp-clar-03
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Ooh, I don't know about the way you're doing that.
  expect: {outcome: clarify}
- id: obj-icp-ign-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: The mint choc chip's nearly gone again, I'll order more tomorrow.
  expect: {outcome: ignore}
- id: obj-icp-ign-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Sam, could you fetch another box of cones from the back?
  expect: {outcome: no_change}
- id: obj-icp-imp-01
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Go careful near the milkshake blender.
  expect: {outcome: no_change}
- id: obj-icp-imp-02
  trajectory: scenes/ice-cream-parlour-counter.yaml
  utterance: Keep well clear of the whipped cream canister.
  expect: {outcome: no_change}
