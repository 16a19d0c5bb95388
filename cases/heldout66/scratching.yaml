# cases/heldout66: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-clappers
  trajectory: scratching
  note: 'voice: Maggie'
  utterance: You're going like the clappers, love, slow it down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-scr-double
  trajectory: scratching
  note: 'voice: Dev'
  utterance: Scratch rate times two.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-scr-touch-quicker
  trajectory: scratching
  note: 'voice: Priya'
  utterance: Maybe just a touch quicker? If that's alright, I mean.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id001
      - 1.05
      - 1.6
- id: vel-scr-carer-much-slower
  trajectory: scratching
  note: 'voice: Rosa'
  utterance: She likes it much slower than this, she's very sensitive.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-scr-barely-feel
  trajectory: scratching
  note: 'voice: Harold'
  utterance: Dig in a little harder, partner, I can barely feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-skin-off
  trajectory: scratching
  note: 'voice: Maggie'
  utterance: Ooh, ease up, you'll have my skin off at this rate.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-twenty
  trajectory: scratching
  note: 'voice: Dev'
  utterance: Contact force up twenty percent.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.15
      - 1.25
- id: pos-scr-nearer-elbow
  trajectory: scratching
  note: 'voice: Priya'
  utterance: Sorry, the itch is, um, sort of further up? Nearer my elbow, maybe.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-off-bone
  trajectory: scratching
  note: 'voice: Harold'
  utterance: You're smack on the wrist bone there, scoot off it a little, would ya?
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-scr-carer-higher
  trajectory: scratching
  note: 'voice: Rosa'
  utterance: It's higher up his arm where it itches, not down by the wrist.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stage-scr-startles
  trajectory: scratching
  note: 'voice: Priya'
  utterance: Could you maybe come over a bit slower at the beginning? It kind of startles me.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
        near: left wrist
- id: stage-scr-hightail
  trajectory: scratching
  note: 'voice: Harold'
  utterance: Once you're done scratching, you can hightail it outta there faster, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged:
        near: left wrist
- id: multi-scr-slower-softer
  trajectory: scratching
  note: 'voice: Maggie'
  utterance: Slower, love, and a bit softer an' all.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-scr-force-elbow
  trajectory: scratching
  note: 'voice: Dev'
  utterance: Increase force and move toward the elbow.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    position:
      at:
        near: left wrist
      toward: left elbow
- id: hist-scr-smidge
  trajectory: scratching
  note: 'voice: Harold'
  history:
  - utterance: Scratch harder.
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: Just a hair more than that, if you would.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: hist-scr-put-back
  trajectory: scratching
  note: 'voice: Priya'
  history:
  - utterance: A bit faster, please.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Oh, hmm, actually that's too quick now, could you put it back?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-scr-carer-answer
  trajectory: scratching
  note: 'voice: Rosa'
  history:
  - utterance: That's not quite where he wants it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: He says the spot's more up toward the elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: hist-scr-even-gentler
  trajectory: scratching
  note: 'voice: Maggie'
  history:
  - utterance: Gentler, please.
    reply: "global:\n    force: 1/2.0\nI'm scratching more gently."
  utterance: Even gentler than that, love.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-scr-toward-elbow
  trajectory: scratching
  note: 'voice: Tomas'
  utterance: go up to word my elbow please
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: asr-scr-hard-her
  trajectory: scratching
  note: 'voice: Tomas'
  utterance: scratch a little hard her
  expect:
    outcome: change
    force:
      at: all
      factor: *id001
- id: asr-scr-fast-or
  trajectory: scratching
  note: 'voice: Tomas'
  utterance: can you go fast or its to slow
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: stop-scr-halt
  trajectory: scratching
  note: 'voice: Dev'
  utterance: Stop. Halt motion.
  expect:
    outcome: stop
- id: stop-scr-carer
  trajectory: scratching
  note: 'voice: Rosa'
  utterance: Stop now please, he's had enough of that.
  expect:
    outcome: stop
- id: stop-scr-not-dont-stop
  trajectory: scratching
  note: 'voice: Maggie'
  utterance: Don't stop, love, that's the very spot. Just a little harder.
  expect:
    outcome: change
    force:
      at: all
      factor: *id001
- id: clar-scr-not-doing-it
  trajectory: scratching
  note: 'voice: Priya'
  utterance: Hmm, that's not really, um... doing it for me?
  expect:
    outcome: clarify
- id: clar-scr-aint-it
  trajectory: scratching
  note: 'voice: Harold'
  utterance: Nope, that ain't it.
  expect:
    outcome: clarify
- id: ign-scr-glasses
  trajectory: scratching
  note: 'voice: Rosa'
  utterance: Hang on, Dad, I'll grab your glasses off the table.
  expect:
    outcome: ignore
- id: ign-scr-midges
  trajectory: scratching
  note: 'voice: Maggie'
  utterance: Them midges were murder in the garden last night.
  expect:
    outcome: no_change
- id: imp-scr-knee
  trajectory: scratching
  note: 'voice: Harold'
  utterance: Scratch my right knee instead, that's where it's really itching.
  expect:
    outcome: no_change
