# cases/heldout36: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-faster-01
  trajectory: scratching
  utterance: You can go quicker than that, you know, I'm not made of glass, honestly my husband used to do it much faster.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-third-02
  trajectory: scratching
  utterance: Cut the speed by a third, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.64, 0.69]
- id: vel-scr-smidge-03
  trajectory: scratching
  utterance: Could it be, I don't know, just a smidge quicker? Only if it's no bother.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Give it a proper good scratch, you're barely touching me.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-scr-lighter-02
  trajectory: scratching
  utterance: He bruises really easily, so a little lighter please.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-scr-twice-03
  trajectory: scratching
  utterance: Force times two on the contact.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: frc-scr-wrist-04
  trajectory: scratching
  utterance: It's a bit raw right by the wrist bone, go easy on it there.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
- id: pos-scr-upchain-01
  trajectory: scratching
  utterance: Nay, it's further up where it itches, towards me elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-away-02
  trajectory: scratching
  utterance: Perhaps, um, a little further from the wrist itself? It's a bit bony.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-scr-toward-03
  trajectory: scratching
  utterance: Actually the itchy spot is right on my wrist, can you get in closer to it?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: Come in slower at the start, she gets startled when it comes at her.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-leave-02
  trajectory: scratching
  utterance: When you've finished, you can zip off a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
- id: multi-scr-01
  trajectory: scratching
  utterance: Faster and harder, both.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: multi-scr-02
  trajectory: scratching
  utterance: I think maybe a bit slower, and, hmm, a little softer too, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force:
      at: all
      factor: [0.6, 0.95]
- id: hist-scr-more-01
  trajectory: scratching
  history:
  - utterance: Scratch harder.
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: Go on then, bit more, that's the ticket.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: hist-scr-otherway-02
  trajectory: scratching
  history:
  - utterance: Go a bit faster.
    reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
  utterance: Oh no, that's the wrong way round, I wanted it slower, not quicker.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-scr-clarify-03
  trajectory: scratching
  history:
  - utterance: Hmm, that's odd.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: She means it's scratching too hard.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-scr-putback-04
  trajectory: scratching
  history:
  - utterance: Lighter, please.
    reply: "global:\n    force: 1/2.0\nI'm scratching more lightly."
  utterance: Actually, um, no, could you put it back how it was? I think.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 2.2]
- id: asr-scr-harder-01
  trajectory: scratching
  utterance: can you scratch hard her on it please
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-scr-faster-02
  trajectory: scratching
  utterance: go fast or its fine
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-scr-upchain-03
  trajectory: scratching
  utterance: up my arm to words the elbow
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: stop-scr-01
  trajectory: scratching
  utterance: Okay, you can stop now, thanks, that's much better.
  expect: {outcome: stop}
- id: stop-scr-02
  trajectory: scratching
  utterance: Stop the scratching, please.
  expect: {outcome: stop}
- id: stop-scr-notstop-03
  trajectory: scratching
  utterance: Stop scratching so hard, you'll have me skin off.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: clar-scr-01
  trajectory: scratching
  utterance: Eh, no, that's not the spot.
  expect: {outcome: clarify}
- id: clar-scr-02
  trajectory: scratching
  utterance: I don't know, it just feels kind of weird, you know?
  expect: {outcome: clarify}
- id: ign-scr-01
  trajectory: scratching
  utterance: This itch has been driving me up the wall all week.
  expect: {outcome: ignore}
- id: ign-scr-02
  trajectory: scratching
  utterance: Remind me to email Priya after this.
  expect: {outcome: no_change}
- id: imp-scr-01
  trajectory: scratching
  utterance: Could you do my back next? That's where it really itches.
  expect: {outcome: no_change}
