# cases/heldout62: held-back set, never tune on it (see README.md)
cases:
- id: obj-bwb-vel-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Chop chop, I've got three bikes waiting.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-bwb-vel-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Could you go about a quarter slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.7, 0.8]
- id: obj-bwb-vel-03
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Take your time going past the oil can, I don't want it tipping.
  expect:
    outcome: change
    velocity:
      at: {near: oil can}
      factor: down
- id: obj-bwb-vel-04
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Way too slow, mate, crank it right up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-bwb-frc-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Bear down harder, that's chain grease, it won't shift with a light wipe.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-bwb-frc-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Lighter on the bit by the tyre levers, you'll send them flying.
  expect:
    outcome: change
    force:
      at: {near: tyre levers}
      factor: down
      unchanged: [4, 8, 21, 25]
- id: obj-bwb-frc-03
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Halve the pressure, will you.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-bwb-pos-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Get in tight against the bench vice, there's filings caught round its base.
  expect:
    outcome: change
    position:
      at: {near: bench vice}
      toward: bench vice
- id: obj-bwb-pos-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Keep your distance from the work lamp, it gets hot.
  expect:
    outcome: change
    position:
      at: {near: work lamp}
      away_from: work lamp
- id: obj-bwb-pos-03
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Budge over to the right a touch.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-bwb-pos-04
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Pull it back towards me a bit, you're wiping too far out.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-bwb-pos-05
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Raise the whole thing up a couple of centimetres.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-bwb-pos-06
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Go closer to the parts tray, there's oil pooled all round it.
  expect:
    outcome: change
    position:
      at: {near: parts tray}
      toward: parts tray
- id: obj-bwb-stage-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Once you're done and heading back, go slower, I'm usually stood right there.
  expect:
    outcome: change
    velocity:
      at: [28, 29]
      factor: down
      unchanged: [10, 15, 21]
- id: obj-bwb-stage-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: You can come in quicker to begin with, it's only the wiping itself that needs to be slow.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [10, 15, 21]
- id: obj-bwb-multi-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Speed it up and ease off the pressure a touch.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-bwb-multi-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Slow down near the degreaser bottle and don't crowd it, the trigger's dodgy.
  expect:
    outcome: change
    velocity:
      at: {near: degreaser bottle}
      factor: down
      unchanged: [4, 10, 15, 24]
    position:
      at: {near: degreaser bottle}
      away_from: degreaser bottle
- id: obj-bwb-multi-03
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Scrub harder round the oil can, and shift forward a bit while you're at it.
  expect:
    outcome: change
    force:
      at: {near: oil can}
      factor: up
      unchanged: [4, 10, 15]
    position: {at: all, direction: forward}
- id: obj-bwb-hist-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  history:
  - {utterance: Move a little to the left., reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."}
  utterance: Ah, no, I meant the other way.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-bwb-hist-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Hmm, forget that, it was better before.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-bwb-hist-03
  trajectory: scenes/bicycle-workshop-bench.yaml
  history:
  - {utterance: 'Can you be gentler around the bench vice?', reply: "bench vice:\n    force: 1/2.0\nI'll be gentler around the bench vice."}
  utterance: Go even gentler than that, it's a nice old vice.
  expect:
    outcome: change
    force:
      at: {near: bench vice}
      factor: down
- id: obj-bwb-hist-04
  trajectory: scenes/bicycle-workshop-bench.yaml
  history:
  - {utterance: 'Hmm, that''s not great.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: You're smearing the oil about rather than lifting it, push harder.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-bwb-asr-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: pressed harder please the grease is still there
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-bwb-asr-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: go closer to the tire leavers
  expect:
    outcome: change
    position:
      at: {near: tyre levers}
      toward: tyre levers
- id: obj-bwb-asr-03
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: slow where by the bench vise
  expect:
    outcome: change
    velocity:
      at: {near: bench vice}
      factor: down
- id: obj-bwb-asr-04
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: less pressure by the degrees a bottle
  expect:
    outcome: change
    force:
      at: {near: degreaser bottle}
      factor: down
- id: obj-bwb-stop-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Stop! The lamp cable's caught on you.
  expect: {outcome: stop}
- id: obj-bwb-stop-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Hang on, stop a sec, I need to move this wheel.
  expect: {outcome: stop}
- id: obj-bwb-stop-03
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Stop scraping so hard, you'll take the varnish off the bench.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-bwb-clar-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Nah, that's not it, mate, not like that on my bench.
  expect: {outcome: clarify}
- id: obj-bwb-clar-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Hmm, I'm not happy with how it's going round the parts tray.
  expect: {outcome: clarify}
- id: obj-bwb-clar-03
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: That looks a bit wrong somehow.
  expect: {outcome: clarify}
- id: obj-bwb-ign-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: That Brompton's been waiting on a part since Tuesday.
  expect: {outcome: ignore}
- id: obj-bwb-ign-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Can someone turn the radio down?
  expect: {outcome: no_change}
- id: obj-bwb-imp-01
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Don't go near the torque wrench, it's just been calibrated.
  expect: {outcome: no_change}
- id: obj-bwb-imp-02
  trajectory: scenes/bicycle-workshop-bench.yaml
  utterance: Be softer around the inner tubes.
  expect: {outcome: no_change}
