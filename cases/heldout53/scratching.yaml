# cases/heldout53: held-back set, never tune on it (see README.md)
cases:

- id: vel-scr-quicker-01
  trajectory: scratching
  utterance: "Oh, that's heavenly, but could you scratch a little quicker? It's like a mosquito convention on there."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: "voice: Dolores, chatty American retiree"

- id: vel-scr-slower-02
  trajectory: scratching
  utterance: "Mum finds that a bit much, can you slow it right down for her?"
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Maria, carer speaking for her father / mother"

- id: vel-scr-double-03
  trajectory: scratching
  utterance: Double the scratch speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
  note: "voice: Raj, lab engineer, terse and technical"

- id: frc-scr-proper-01
  trajectory: scratching
  utterance: "Give it a proper good scratch, love, you're only tickling."
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: frc-scr-tiny-02
  trajectory: scratching
  utterance: "Um, would it be possible to, er, press just a tiny bit lighter? Only a tiny bit."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Tom, anxious, hedges a lot"

- id: frc-scr-cut-03
  trajectory: scratching
  utterance: Force is far too high. Cut it substantially.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
  note: "voice: Raj, lab engineer, terse and technical"

- id: frc-scr-bruise-04
  trajectory: scratching
  utterance: "She's got a bruise just there on the wrist, so lighter there please."
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
  note: "voice: Maria, carer speaking for her father / mother"

- id: pos-scr-up-01
  trajectory: scratching
  utterance: "It's higher up than that, love, more towards me elbow."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: pos-scr-away-02
  trajectory: scratching
  utterance: "Sweetie, you're right on my wrist bone and it's kinda bony there, can you scoot off it a bit?"
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: "voice: Dolores, chatty American retiree"

- id: pos-scr-up-arm-03
  trajectory: scratching
  utterance: "I think, um, the itch is maybe a bit further up my arm? Sort of... yeah, further up."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: "voice: Tom, anxious, hedges a lot"

- id: stage-scr-leave-01
  trajectory: scratching
  utterance: When you pull away from her at the end, go slower, the quick movement makes her jump.
  expect:
    outcome: change
    velocity:
      at: [13]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: "voice: Maria, carer speaking for her father / mother"

- id: stage-scr-approach-02
  trajectory: scratching
  utterance: "Approach phase: speed up. Leave contact speed alone."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: *id001
  note: "voice: Raj, lab engineer, terse and technical"

- id: multi-scr-01
  trajectory: scratching
  utterance: "Slower, love, and dig in a bit harder, it's a right deep itch."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [1.05, 1.8]
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: multi-scr-02
  trajectory: scratching
  utterance: "Could you go up toward my elbow a smidge and make it gentler while you're at it?"
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
    force: {at: all, factor: down}
  note: "voice: Dolores, chatty American retiree"

- id: hist-scr-overshot-01
  trajectory: scratching
  history:
  - utterance: Increase force.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Overshot. Back off slightly.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.5, 0.95]
  note: "voice: Raj, lab engineer, terse and technical"

- id: hist-scr-same-02
  trajectory: scratching
  history:
  - utterance: Go a bit quicker, love.
    reply: "global:\n    velocity: 1.5\nI'm going a bit quicker."
  utterance: Same again, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 2.0]
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: hist-scr-answer-03
  trajectory: scratching
  history:
  - utterance: "Hmm, it's, er, not quite doing it for me."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Er, harder, I think. Just a little.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
  note: "voice: Tom, anxious, hedges a lot"

- id: asr-scr-harder-01
  trajectory: scratching
  utterance: scratch hard or its still itchy
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: asr-scr-faster-02
  trajectory: scratching
  utterance: a bit fast her
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.7]
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: asr-scr-toward-03
  trajectory: scratching
  utterance: go up to wards the elbow a bit
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: asr-scr-rough-04
  trajectory: scratching
  utterance: to rough on the risk
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: stop-scr-01
  trajectory: scratching
  utterance: Stop the scratch cycle now.
  expect: {outcome: stop}
  note: "voice: Raj, lab engineer, terse and technical"

- id: stop-scr-02
  trajectory: scratching
  utterance: "Oh, sorry, sorry, could you stop? I think I'm going to sneeze."
  expect: {outcome: stop}
  note: "voice: Tom, anxious, hedges a lot"

- id: stop-scr-notstop-03
  trajectory: scratching
  utterance: "Stop going round the same spot by me wrist, it's further up where it itches."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: clar-scr-01
  trajectory: scratching
  utterance: "Hmm, no, that's... that's not it, honey."
  expect: {outcome: clarify}
  note: "voice: Dolores, chatty American retiree"

- id: clar-scr-02
  trajectory: scratching
  utterance: "Mum's screwing her face up, I'm not sure she's keen on that."
  expect: {outcome: clarify}
  note: "voice: Maria, carer speaking for her father / mother"

- id: ign-scr-01
  trajectory: scratching
  utterance: Our Brenda had one of these robots at her care home, you know.
  expect: {outcome: ignore}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: ign-scr-02
  trajectory: scratching
  utterance: "Anyone want a coffee? I'm heading to the kitchen."
  expect: {outcome: ignore}
  note: "voice: Raj, lab engineer, terse and technical"

- id: imp-scr-01
  trajectory: scratching
  utterance: "Could you rub some of that anti-itch cream on it after, hon?"
  expect: {outcome: no_change}
  note: "voice: Dolores, chatty American retiree"
