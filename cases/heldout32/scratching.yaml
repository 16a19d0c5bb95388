# cases/heldout32: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-nuts-01
  trajectory: scratching
  utterance: Man, that's slow, can you scratch it faster? It's driving me nuts.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-sorry-02
  trajectory: scratching
  utterance: Would it be possible to go just slightly slower? Sorry.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: vel-scr-double-03
  trajectory: scratching
  utterance: Double the stroke speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-scr-rightdown-04
  trajectory: scratching
  utterance: Ooh, that's far too quick, slow it right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: frc-scr-dig-01
  trajectory: scratching
  utterance: Dig in a bit harder, love.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-scr-half-02
  trajectory: scratching
  utterance: Cut the force by half.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: frc-scr-thin-03
  trajectory: scratching
  utterance: Go easier on him, his skin's quite thin.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: pos-scr-halfway-01
  trajectory: scratching
  utterance: The itch is more up my arm, like halfway to the elbow, move up some.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-bone-02
  trajectory: scratching
  utterance: Keep off the actual wrist bone, it's sore there.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-scr-closerin-03
  trajectory: scratching
  utterance: Maybe a touch closer in to my wrist? I think that's where it is.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: Approach phase is too slow, speed it up.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-clonked-02
  trajectory: scratching
  utterance: When you've done and you're pulling away, go slower, you nearly clonked me last time.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: down
      unchanged: *id001
- id: multi-scr-itch-01
  trajectory: scratching
  utterance: Faster and harder, it's a real bad itch.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: multi-scr-tiny-02
  trajectory: scratching
  utterance: Could you, um, go a little slower and maybe a tiny bit softer too?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
    force:
      at: all
      factor: [0.55, 0.96]
- id: hist-scr-evenharder-01
  trajectory: scratching
  history:
  - {utterance: Scratch harder., reply: "global:\n    force: 2.0\nI'm scratching harder."}
  utterance: Even harder, go on.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: hist-scr-forget-02
  trajectory: scratching
  history:
  - {utterance: Slow down., reply: "global:\n    velocity: 1/2.0\nI'm slowing down."}
  utterance: Actually, forget I said that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.7, 2.3]
- id: hist-scr-otherway-03
  trajectory: scratching
  history:
  - {utterance: Move a bit toward my elbow., reply: "left elbow:\n    attract: 1.5\nI'm moving a bit toward your\
      \ elbow."}
  utterance: Nah, wrong way, go back the other way.
  expect:
    outcome: change
    position:
      at: {closest: left elbow, count: 4}
      away_from: left elbow
- id: hist-scr-spot-04
  trajectory: scratching
  history:
  - {utterance: 'Hmm, that''s not it.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: The spot's higher, nearer my elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: asr-scr-hardher-01
  trajectory: scratching
  utterance: you can scratch hard her than that
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-scr-towords-02
  trajectory: scratching
  utterance: can you move up to words my elbow
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: asr-scr-fastor-03
  trajectory: scratching
  utterance: go fast or its itchy
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: stop-scr-gotit-01
  trajectory: scratching
  utterance: Okay, stop, stop, that's got it, thanks.
  expect: {outcome: stop}
- id: stop-scr-sneeze-02
  trajectory: scratching
  utterance: Sorry, could you stop for a moment? I need to sneeze.
  expect: {outcome: stop}
- id: stop-scr-goingat-03
  trajectory: scratching
  utterance: Stop going at it so fast, love.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: clar-scr-nope-01
  trajectory: scratching
  utterance: Nope. Not like that.
  expect: {outcome: clarify}
- id: clar-scr-face-02
  trajectory: scratching
  utterance: Oh, he's screwing his face up at that, he's not keen.
  expect: {outcome: clarify}
- id: ign-scr-puppy-01
  trajectory: scratching
  utterance: Me grandson's got a new puppy, you know.
  expect: {outcome: ignore}
- id: ign-scr-neat-02
  trajectory: scratching
  utterance: Boy, this thing's pretty neat, isn't it?
  expect: {outcome: no_change}
- id: imp-scr-neck-01
  trajectory: scratching
  utterance: Could you do the back of his neck after, he's itchy there too?
  expect: {outcome: no_change}
