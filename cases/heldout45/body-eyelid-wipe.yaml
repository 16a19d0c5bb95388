# cases/heldout45: held-back set, never tune on it (see README.md)
cases:
- id: vel-eye-slower-little-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Could you slow it down a little? It's making me blink.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-eye-quicker-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Oh, you can go a good bit quicker than that, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.3, 3.0]
- id: vel-eye-right-slower-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Slower round my right eye, please.
  expect:
    outcome: change
    velocity:
      at: {near: right eye}
      factor: down
      unchanged: [1, 20]
- id: vel-eye-left-one-04
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Take your time on the left one.
  expect:
    outcome: change
    velocity:
      at: {near: left eye}
      factor: down
      unchanged: [1, 20]
- id: vel-eye-far-too-slow-05
  trajectory: scenes/eyelid-wipe.yaml
  utterance: That's far too slow, I'll be here all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: frc-eye-little-firmer-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Press a little more firmly, I can hardly feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 2.05]
- id: frc-eye-heavy-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Ooh, that's a bit heavy on my eyelids.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-eye-carer-right-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: She says it's tender on the right, can you lighten up there?
  expect:
    outcome: change
    force:
      at: {near: right eye}
      factor: down
- id: frc-eye-left-side-04
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Don't press as hard on the left side.
  expect:
    outcome: change
    force:
      at: {near: left eye}
      factor: down
- id: frc-eye-half-05
  trajectory: scenes/eyelid-wipe.yaml
  utterance: About half the pressure would be nicer, dear.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-eye-nose-away-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: You're a bit close to my nose there.
  expect:
    outcome: change
    position:
      at: {closest: nose, count: 4}
      away_from: nose
- id: pos-eye-higher-lashes-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Go a touch higher, you're catching my lashes.
  expect:
    outcome: change
    position:
      at: [4, 5, 8, 9, 12, 13, 16, 17]
      direction: up
- id: pos-eye-left-shift-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Could you shift it a smidge to the left?
  expect:
    outcome: change
    position:
      at: [4, 5, 8, 9, 12, 13, 16, 17]
      direction: left
- id: pos-eye-lower-brow-04
  trajectory: scenes/eyelid-wipe.yaml
  utterance: A bit lower, you're up on my eyebrow.
  expect:
    outcome: change
    position:
      at: [4, 5, 8, 9, 12, 13, 16, 17]
      direction: down
- id: pos-eye-closer-right-05
  trajectory: scenes/eyelid-wipe.yaml
  utterance: You can come in closer to my right eye, it's fine.
  expect:
    outcome: change
    position:
      at: {near: right eye}
      toward: right eye
- id: pos-eye-left-sore-06
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Not so near my left eye, it's the sore one.
  expect:
    outcome: change
    position:
      at: {near: left eye}
      away_from: left eye
- id: stage-eye-come-in-slowly-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Can you come in more slowly towards my face?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 8, 9, 12, 13, 16, 17, 19, 20]
- id: stage-eye-pull-away-faster-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: When you pull away at the end, you can go a bit faster.
  expect:
    outcome: change
    velocity:
      at: [19, 20]
      factor: up
      unchanged: [1, 2, 4, 5, 8, 9, 12, 13, 16, 17]
- id: stage-eye-dawdle-in-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: No need to dawdle on the way in.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [4, 5, 8, 9, 12, 13, 16, 17, 19, 20]
- id: multi-eye-slower-gentler-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: A bit slower, and gentler on my lids as well.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-eye-right-lighter-quicker-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Lighter on the right eye, and a bit quicker overall.
  expect:
    outcome: change
    force:
      at: {near: right eye}
      factor: down
    velocity: {at: all, factor: up}
- id: multi-eye-higher-softer-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Go a tad higher and don't press so hard.
  expect:
    outcome: change
    position:
      at: [4, 5, 8, 9, 12, 13, 16, 17]
      direction: up
    force: {at: all, factor: down}
- id: hist-eye-even-slower-01
  trajectory: scenes/eyelid-wipe.yaml
  history:
  - {utterance: Slow down a little., reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: Slower again, these lids are tender.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-eye-undo-press-02
  trajectory: scenes/eyelid-wipe.yaml
  history:
  - {utterance: Press a bit harder., reply: "global:\n    force: 1.5\nI'm pressing a little harder."}
  utterance: Oh no, that's worse, go back to how it was before.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.55, 0.8]
- id: hist-eye-clarify-answer-03
  trajectory: scenes/eyelid-wipe.yaml
  history:
  - {utterance: That feels strange around my left eye., reply: "global:\n    clarification: true\nWhat would you like me to\
      \ change around your left eye?"}
  utterance: It's just pressing a bit too much.
  expect:
    outcome: change
    force:
      at: {near: left eye}
      factor: down
- id: hist-eye-other-way-04
  trajectory: scenes/eyelid-wipe.yaml
  history:
  - {utterance: A little to the left., reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."}
  utterance: No, no, the other way, dear.
  expect:
    outcome: change
    position:
      at: [4, 5, 8, 9, 12, 13, 16, 17]
      direction: right
- id: hist-eye-meant-leaving-05
  trajectory: scenes/eyelid-wipe.yaml
  history:
  - {utterance: Slower coming in., reply: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nI'm coming\
      \ in more slowly."}
  utterance: No, sorry, I meant when you're leaving.
  expect:
    outcome: change
    velocity:
      at: [19, 20]
      factor: down
      unchanged: [4, 5, 8, 9, 12, 13, 16, 17]
- id: asr-eye-write-i-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: less pressure on the write I
  expect:
    outcome: change
    force:
      at: {near: right eye}
      factor: down
- id: asr-eye-slowed-water-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: slowed down a bit its making my eyes water
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-eye-knows-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: you're too close to my knows
  expect:
    outcome: change
    position:
      at: {closest: nose, count: 4}
      away_from: nose
- id: asr-eye-for-head-04
  trajectory: scenes/eyelid-wipe.yaml
  utterance: go a little higher towards my for head
  expect:
    outcome: change
    position:
      at: [4, 5, 8, 9, 12, 13, 16, 17]
      direction: up
- id: asr-eye-quick-her-05
  trajectory: scenes/eyelid-wipe.yaml
  utterance: i think you can go a bit quick her with that pad
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: stop-eye-gone-in-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Stop! Stop! Something's stinging in my eye!
  expect: {outcome: stop}
- id: stop-eye-blow-nose-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Could you stop now please, I need to blow my nose.
  expect: {outcome: stop}
- id: stop-eye-enough-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Right, my eyes have had enough, stop please.
  expect: {outcome: stop}
- id: stop-eye-dont-stop-04
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Don't stop, that's really soothing actually.
  expect: {outcome: no_change}
- id: clar-eye-not-sure-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: I'm not keen on that, whatever you just did.
  expect: {outcome: clarify}
- id: clar-eye-odd-right-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: That feels a bit odd on my right eye.
  expect: {outcome: clarify}
- id: clar-eye-not-like-that-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Oh no, that's not how the nurse does it.
  expect: {outcome: clarify}
- id: ign-eye-glasses-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: My granddaughter picked these new glasses out for me.
  expect: {outcome: ignore}
- id: ign-eye-lunchtime-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Do you know if they're doing fish for lunch today?
  expect: {outcome: no_change}
- id: ign-eye-cataract-03
  trajectory: scenes/eyelid-wipe.yaml
  utterance: I had my cataract done on this side last spring.
  expect: {outcome: no_change}
- id: imp-eye-warmer-pad-01
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Could you warm the pad up a bit more?
  expect: {outcome: no_change}
- id: imp-eye-ears-02
  trajectory: scenes/eyelid-wipe.yaml
  utterance: Can you do behind my ears as well while you're there?
  expect: {outcome: no_change}
