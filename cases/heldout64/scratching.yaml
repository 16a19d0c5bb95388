# cases/heldout64: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-faster-01
  trajectory: scratching
  utterance: Oh, this itch is driving me up the wall, can you go quicker? You're so slow it's just tickling.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Brenda (chatty, American)'
- id: vel-scr-slower-02
  trajectory: scratching
  utterance: Reduce scratch speed by a third.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.63, 0.7]
  note: 'voice: Raj (terse lab engineer)'
- id: vel-scr-faster-03
  trajectory: scratching
  utterance: Get a shift on, love, it's not a funeral.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Maybe, um, a little harder? Only if that's alright.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: Theo (hedges a lot)'
- id: frc-scr-lighter-02
  trajectory: scratching
  utterance: Easy, easy, you're scratching him raw, much lighter please.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
  note: 'voice: Marisol (carer speaking for a parent)'
- id: frc-scr-double-03
  trajectory: scratching
  utterance: Contact force times two.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
  note: 'voice: Raj (terse lab engineer)'
- id: frc-scr-softer-04
  trajectory: scratching
  utterance: Ooh, that's a tad scratchy, hon, could you go a touch softer for me?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: Brenda (chatty, American)'
- id: pos-scr-up-chain-01
  trajectory: scratching
  utterance: It's further up me arm, love, that's where it's itching.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: pos-scr-toward-elbow-02
  trajectory: scratching
  utterance: Shift the contact region slightly toward the elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Raj (terse lab engineer)'
- id: pos-scr-away-wrist-03
  trajectory: scratching
  utterance: Not so close to the wrist, hon, that's where my bracelet sits and it rubs.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: Brenda (chatty, American)'
- id: pos-scr-toward-wrist-04
  trajectory: scratching
  utterance: Um, could you get a little closer in, like right on the wrist bone? I think that's where it is.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
  note: 'voice: Theo (hedges a lot)'
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: When you bring it in to start with, go slower, he flinches if it comes at him fast.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: 'voice: Marisol (carer speaking for a parent)'
- id: stage-scr-retreat-02
  trajectory: scratching
  utterance: After the scratch cycle, retract at higher speed.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
  note: 'voice: Raj (terse lab engineer)'
- id: multi-scr-fast-light-01
  trajectory: scratching
  utterance: Okay, so quicker, but lighter, like a little tickle, you know what I mean?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}
  note: 'voice: Brenda (chatty, American)'
- id: multi-scr-approach-harder-02
  trajectory: scratching
  utterance: Um, could you come in slower at the start, and then, er, scratch a bit harder once you're on my arm?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
    force:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: Theo (hedges a lot)'
- id: hist-scr-even-faster-01
  trajectory: scratching
  history:
  - {utterance: 'Faster, love.', reply: "global:\n    velocity: 2.0\nI'm scratching faster."}
  utterance: Even quicker than that, it's still itching summat rotten.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: hist-scr-other-way-02
  trajectory: scratching
  history:
  - {utterance: Move up the arm., reply: "left elbow:\n    attract: 2.0\nI'm moving up toward your elbow."}
  utterance: Nope, wrong way. Reverse it.
  expect:
    outcome: change
    position:
      at: [4, 6, 8, 10, 12]
      away_from: left elbow
  note: 'voice: Raj (terse lab engineer)'
- id: hist-scr-clar-answer-03
  trajectory: scratching
  history:
  - {utterance: 'Hmm, no, that''s not really doing it for me.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: Harder, honestly, I can barely feel it.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: Brenda (chatty, American)'
- id: asr-scr-harder-01
  trajectory: scratching
  utterance: scratch hard her its not doing anything
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: Walt (badly recognised speech, ASR output)'
- id: asr-scr-up-arm-02
  trajectory: scratching
  utterance: a little higher up my four arm
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Walt (badly recognised speech, ASR output)'
- id: asr-scr-slower-03
  trajectory: scratching
  utterance: he says slow dan its to fast
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Marisol (carer speaking for a parent)'
- id: stop-scr-explicit-01
  trajectory: scratching
  utterance: Okay, okay, you can stop now, sweetie, that itch is all gone!
  expect: {outcome: stop}
  note: 'voice: Brenda (chatty, American)'
- id: stop-scr-explicit-02
  trajectory: scratching
  utterance: Please stop, he's had enough now.
  expect: {outcome: stop}
  note: 'voice: Marisol (carer speaking for a parent)'
- id: stop-scr-notstop-03
  trajectory: scratching
  utterance: Don't stop, love, that's grand, right on the spot.
  expect: {outcome: ignore}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: clar-scr-01
  trajectory: scratching
  utterance: Hmm, I'm, uh, not sure that's quite... hmm.
  expect: {outcome: clarify}
  note: 'voice: Theo (hedges a lot)'
- id: clar-scr-02
  trajectory: scratching
  utterance: Not ideal. Adjust it.
  expect: {outcome: clarify}
  note: 'voice: Raj (terse lab engineer)'
- id: ign-scr-01
  trajectory: scratching
  utterance: Our Barry's taking me to Whitby on Saturday for fish and chips.
  expect: {outcome: ignore}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: ign-scr-02
  trajectory: scratching
  utterance: Can someone grab me the other laptop off the bench?
  expect: {outcome: ignore}
  note: 'voice: Raj (terse lab engineer)'
- id: imp-scr-01
  trajectory: scratching
  utterance: Could you do my ankle after this? That's where it really itches.
  expect: {outcome: no_change}
  note: 'voice: Brenda (chatty, American)'
