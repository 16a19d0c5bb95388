# cases/heldout53: held-back set, never tune on it (see README.md)
cases:
- id: vel-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: I don't want to be a bother, but could it maybe go a wee bit slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: You can go faster than that, I've got a bus to catch.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: Could you go at about a third of the speed?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.3, 0.37]
- id: vel-tnail-04
  trajectory: scenes/toenail-filing.yaml
  utterance: Slower on my little toe, it's fiddly.
  expect:
    outcome: change
    velocity:
      at: {near: right little toe}
      factor: down
      unchanged: {near: left big toe}
- id: vel-tnail-05
  trajectory: scenes/toenail-filing.yaml
  utterance: Speed it up a fair bit on the left foot.
  expect:
    outcome: change
    velocity:
      at: {near: left big toe}
      factor: up
      unchanged: {near: right little toe}
- id: frc-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: Bit lighter with the file, please.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: Ouch, that's far too much pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: Press a little harder on the big toes, those nails are thick.
  expect:
    outcome: change
    force:
      at: {near: right big toe}
      factor: [1.05, 1.6]
- id: frc-tnail-04
  trajectory: scenes/toenail-filing.yaml
  utterance: Gentler on my left big toe, it's sore underneath.
  expect:
    outcome: change
    force:
      at: {near: left big toe}
      factor: down
      unchanged: {near: right big toe}
- id: frc-tnail-05
  trajectory: scenes/toenail-filing.yaml
  utterance: Double the pressure on that little toenail, it's like a rhino horn.
  expect:
    outcome: change
    force:
      at: {near: right little toe}
      factor: [1.85, 2.1]
      unchanged: {near: left big toe}
- id: pos-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: Keep clear of my little toe, there's a corn on it.
  expect:
    outcome: change
    position:
      at: {near: right little toe}
      away_from: right little toe
- id: pos-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: Get in a bit closer to my little toe, you're missing the edge of the nail.
  expect:
    outcome: change
    position:
      at: {near: right little toe}
      toward: right little toe
- id: pos-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: You're catching the skin at the very end of my right big toe, come up a bit.
  expect:
    outcome: change
    position:
      at: {near: right big toe}
      toward: right ankle
- id: pos-tnail-04
  trajectory: scenes/toenail-filing.yaml
  utterance: On the left one, work a little further up the foot.
  expect:
    outcome: change
    position:
      at: {near: left big toe}
      toward: left ankle
- id: pos-tnail-05
  trajectory: scenes/toenail-filing.yaml
  utterance: Don't get so close to my left big toe, there's an ingrown bit.
  expect:
    outcome: change
    position:
      at: {near: left big toe}
      away_from: left big toe
- id: pos-tnail-06
  trajectory: scenes/toenail-filing.yaml
  utterance: Stay closer to the big toe on the right, you keep wandering off it.
  expect:
    outcome: change
    position:
      at: {near: right big toe}
      toward: right big toe
- id: stage-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: When you're coming down to my feet, go slower.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15]
- id: stage-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: Once you've finished, get away a bit faster.
  expect:
    outcome: change
    velocity:
      at: [16]
      factor: [1.05, 1.6]
      unchanged: [3, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15]
- id: stage-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: Slow the approach right down, it looks like it's about to stab me.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: [0.33, 0.6]
      unchanged: [3, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15]
- id: multi-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: Slow down overall, and press less on the little toe.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: right little toe}
      factor: down
      unchanged: {near: left big toe}
- id: multi-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: A bit faster and a bit firmer, you're being ever so timid.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: all
      factor: [1.05, 1.6]
- id: multi-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: Lighter on the right big toe and keep away from my little toe.
  expect:
    outcome: change
    force:
      at: {near: right big toe}
      factor: down
      unchanged: {near: left big toe}
    position:
      at: {near: right little toe}
      away_from: right little toe
- id: multi-tnail-04
  trajectory: scenes/toenail-filing.yaml
  utterance: Slow down on the left foot and ease off the pressure a touch everywhere.
  expect:
    outcome: change
    velocity:
      at: {near: left big toe}
      factor: down
      unchanged: {near: right little toe}
    force:
      at: all
      factor: [0.6, 0.95]
- id: hist-tnail-01
  trajectory: scenes/toenail-filing.yaml
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Hmm, a bit less than that.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-tnail-02
  trajectory: scenes/toenail-filing.yaml
  history:
  - {utterance: Slow down on my little toe., reply: "right little toe:\n    velocity: 1/2.0\nI'm slowing down at your little toe."}
  utterance: Even slower round that one, please.
  expect:
    outcome: change
    velocity:
      at: {near: right little toe}
      factor: down
      unchanged: {near: left big toe}
- id: hist-tnail-03
  trajectory: scenes/toenail-filing.yaml
  history:
  - {utterance: Lighter on my right big toe., reply: "right big toe:\n    force: 1/2.0\nI'm being gentler on your right big toe."}
  utterance: Sorry, I meant the left big toe.
  expect:
    outcome: change
    force:
      at: {near: left big toe}
      factor: down
- id: hist-tnail-04
  trajectory: scenes/toenail-filing.yaml
  history:
  - {utterance: Keep away from my little toe., reply: "right little toe:\n    attract: 1/2.0\nI'm keeping away from your little toe."}
  utterance: Forget that, it's fine.
  expect:
    outcome: change
    position:
      at: {near: right little toe}
      toward: right little toe
- id: hist-tnail-05
  trajectory: scenes/toenail-filing.yaml
  history:
  - {utterance: That's not right at all., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: My chiropodist goes a lot slower than you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.6]
- id: asr-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: not so hard on my write big toe
  expect:
    outcome: change
    force:
      at: {near: right big toe}
      factor: down
      unchanged: {near: left big toe}
- id: asr-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: keep away from my little tow
  expect:
    outcome: change
    position:
      at: {near: right little toe}
      away_from: right little toe
- id: asr-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: go up towards my uncle a bit on the left foot
  expect:
    outcome: change
    position:
      at: {near: left big toe}
      toward: left ankle
- id: asr-tnail-04
  trajectory: scenes/toenail-filing.yaml
  utterance: press hard her it's barely doing anything
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: stop-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: Ow, stop, you've nicked me!
  expect: {outcome: stop}
- id: stop-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: Please stop, I want to have a look at that toe myself.
  expect: {outcome: stop}
- id: stop-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: Can you stop now, that'll do for today.
  expect: {outcome: stop}
- id: stop-tnail-04
  trajectory: scenes/toenail-filing.yaml
  utterance: You can stop leaning on it so hard, it's only a toenail.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: clar-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: That's not how my chiropodist does it.
  expect: {outcome: clarify}
- id: clar-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: Something feels funny with my left big toe.
  expect: {outcome: clarify}
- id: clar-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: Oh, I don't know, that's just not right.
  expect: {outcome: clarify}
- id: ign-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: These slippers were a Christmas present from my sister.
  expect: {outcome: ignore}
- id: ign-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: I haven't been able to reach my own feet for years.
  expect: {outcome: ignore}
- id: ign-tnail-03
  trajectory: scenes/toenail-filing.yaml
  utterance: What time is the physio coming round?
  expect: {outcome: ignore}
- id: imp-tnail-01
  trajectory: scenes/toenail-filing.yaml
  utterance: Could you paint them pink afterwards?
  expect: {outcome: no_change}
- id: imp-tnail-02
  trajectory: scenes/toenail-filing.yaml
  utterance: While you're at it, do my fingernails too.
  expect: {outcome: no_change}
