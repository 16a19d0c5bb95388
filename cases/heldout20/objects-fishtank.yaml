# cases/heldout20: held-back set, never tune on it (see README.md)
cases:
- id: obj-tnk-vel-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Could you go a bit slower? The fish are getting spooked.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-tnk-vel-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Speed it up by about a third, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.42]
- id: obj-tnk-vel-03
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Go slower over the thermometer, it's only stuck on with a sucker.
  expect:
    outcome: change
    velocity:
      at: {near: thermometer}
      factor: down
      unchanged: {near: castle}
- id: obj-tnk-vel-04
  trajectory: scenes/fish-tank-glass.yaml
  utterance: You can zip along faster past the heater, the glass is clean there.
  expect:
    outcome: change
    velocity:
      at: {near: heater}
      factor: up
      unchanged: {near: filter}
- id: obj-tnk-frc-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Press harder, there's green gunk all over the glass.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-tnk-frc-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Ease off the pressure a touch, I don't want the glass cracking.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-tnk-frc-03
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Scrub harder near the castle, the algae's thick there.
  expect:
    outcome: change
    force:
      at: {near: castle}
      factor: up
      unchanged: {near: heater}
- id: obj-tnk-frc-04
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Don't lean on it so much by the filter.
  expect:
    outcome: change
    force:
      at: {near: filter}
      factor: down
      unchanged: {near: treasure chest}
- id: obj-tnk-pos-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Go closer to the treasure chest, there's a smear just in front of it.
  expect:
    outcome: change
    position:
      at: {near: treasure chest}
      toward: treasure chest
- id: obj-tnk-pos-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Give the heater a wide berth, its cable's clipped on the outside.
  expect:
    outcome: change
    position:
      at: {near: heater}
      away_from: heater
- id: obj-tnk-pos-03
  trajectory: scenes/fish-tank-glass.yaml
  utterance: A little lower, you're missing the bottom strip of glass.
  expect:
    outcome: change
    position: {at: all, direction: down}
- id: obj-tnk-pos-04
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Go a bit further to the right, you keep missing the corner.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-tnk-pos-05
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Get a bit nearer the filter, that top corner's still mucky.
  expect:
    outcome: change
    position:
      at: {near: filter}
      toward: filter
- id: obj-tnk-stage-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Come at the tank more slowly, you'll frighten them.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [5, 8, 14, 16]
- id: obj-tnk-stage-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: When you're done, back away quicker, I need to get past.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [3, 5, 8, 14, 16]
- id: obj-tnk-stage-03
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Go slower while you're actually wiping, getting there is fine.
  expect:
    outcome: change
    velocity:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
      factor: down
      unchanged: [1, 2, 18, 19]
- id: obj-tnk-multi-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Faster and a bit firmer please.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-tnk-multi-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Gentler near the castle and move over a little to the left.
  expect:
    outcome: change
    force:
      at: {near: castle}
      factor: down
      unchanged: {near: heater}
    position: {at: all, direction: left}
- id: obj-tnk-multi-03
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Slow down, and don't come so close to the thermometer.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    position:
      at: {near: thermometer}
      away_from: thermometer
- id: obj-tnk-hist-01
  trajectory: scenes/fish-tank-glass.yaml
  history:
  - {utterance: Press a bit harder on the glass., reply: "global:\n    force: 1.5\nI'm pressing a little\
      \ harder."}
  utterance: Even more, it's still streaky.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-tnk-hist-02
  trajectory: scenes/fish-tank-glass.yaml
  history:
  - {utterance: Shift left a bit., reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little\
      \ to the left."}
  utterance: Whoops, no, the other way from that.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-tnk-hist-03
  trajectory: scenes/fish-tank-glass.yaml
  history:
  - {utterance: Slower by the heater., reply: "heater:\n    velocity: 1/2.0\nI'll slow down by the heater."}
  utterance: Hmm, undo that, it was fine before.
  expect:
    outcome: change
    velocity:
      at: {near: heater}
      factor: up
      unchanged: {near: filter}
- id: obj-tnk-hist-04
  trajectory: scenes/fish-tank-glass.yaml
  history:
  - {utterance: That doesn't look right by the castle., reply: "global:\n    clarification: true\nWhat\
      \ would you like me to change near the castle?"}
  utterance: You're too close to it, the ornament's right up against the glass.
  expect:
    outcome: change
    position:
      at: {near: castle}
      away_from: castle
- id: obj-tnk-asr-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Go slower near the heat her.
  expect:
    outcome: change
    velocity:
      at: {near: heater}
      factor: down
      unchanged: {near: filter}
- id: obj-tnk-asr-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Press a bit hard or on the glass.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-tnk-asr-03
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Keep away from the pressure chest.
  expect:
    outcome: change
    position:
      at: {near: treasure chest}
      away_from: treasure chest
- id: obj-tnk-asr-04
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Gentle round the thermo meter.
  expect:
    outcome: change
    force:
      at: {near: thermometer}
      factor: down
      unchanged: {near: castle}
- id: obj-tnk-stop-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Stop, stop, the lid's come off!
  expect: {outcome: stop}
- id: obj-tnk-stop-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Right, that's enough of the glass now, stop please.
  expect: {outcome: stop}
- id: obj-tnk-stop-03
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Stop leaning on the glass like that, you'll crack it.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-tnk-stop-04
  trajectory: scenes/fish-tank-glass.yaml
  utterance: No need to stop, the fish don't mind you.
  expect: {outcome: ignore}
- id: obj-tnk-clar-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Ooh, I'm not keen on that, whatever you just did.
  expect: {outcome: clarify}
- id: obj-tnk-clar-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Something looks off near the filter.
  expect: {outcome: clarify}
- id: obj-tnk-ign-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: That little orange one's called Nemo, he's the cheeky one.
  expect: {outcome: ignore}
- id: obj-tnk-imp-01
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Could you sprinkle a bit of food in while you're there?
  expect: {outcome: no_change}
- id: obj-tnk-imp-02
  trajectory: scenes/fish-tank-glass.yaml
  utterance: Turn the heater up a notch, they like it warm.
  expect: {outcome: no_change}
