# cases/heldout65: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: "He says it's far too slow, he wants it much quicker."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
  note: "voice: Carol, carer speaking for the person"
- id: vel-scr-02
  trajectory: scratching
  utterance: "I wonder if you could, um, ease off the speed just slightly?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: vel-scr-03
  trajectory: scratching
  utterance: Drop the speed to half of what it is.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: frc-scr-01
  trajectory: scratching
  utterance: "Give it a good hard scratch, pet, dinnae be shy."
  expect:
    outcome: change
    force:
      at: all
      factor: up
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: frc-scr-02
  trajectory: scratching
  utterance: "It might be, I don't know, maybe a tiny bit too firm? Sorry."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: frc-scr-03
  trajectory: scratching
  utterance: Increase force fifty percent.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.4, 1.6]
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: frc-scr-04
  trajectory: scratching
  utterance: "It's that maddening sort of itch, you know the kind, you could scratch twice as hard as that and I'd still be wanting more."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 2.2]
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: pos-scr-01
  trajectory: scratching
  utterance: "The itch is further up, nearer his elbow."
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
  note: "voice: Carol, carer speaking for the person"
- id: pos-scr-02
  trajectory: scratching
  utterance: "Ye're right on my wrist bone there, shift off it a wee bit."
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: pos-scr-03
  trajectory: scratching
  utterance: "Shift the scratch point proximally, toward the elbow."
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: stage-scr-01
  trajectory: scratching
  utterance: "You take forever getting to my arm, could you get there a bit quicker? I'm not getting any younger."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [1.05, 1.6]
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: stage-scr-02
  trajectory: scratching
  utterance: "When it pulls away afterwards it goes off too fast, it startles her."
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: "voice: Carol, carer speaking for the person"
- id: multi-scr-01
  trajectory: scratching
  utterance: "Harder and quicker, pet, it's driving me daft."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: multi-scr-02
  trajectory: scratching
  utterance: "She'd like it slower, and a bit further up toward the elbow."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at:
        near: left wrist
      toward: left elbow
  note: "voice: Carol, carer speaking for the person"
- id: hist-scr-01
  trajectory: scratching
  history:
  - utterance: Move up the arm a little.
    reply: "left elbow:\n    attract: 1.5\nI'm moving a little toward your elbow."
  utterance: "Further again, same direction."
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: hist-scr-02
  trajectory: scratching
  history:
  - utterance: "Maybe scratch a bit harder?"
    reply: "global:\n    force: 1.5\nI'm scratching a little harder."
  utterance: "Hmm, no, sorry, the other way, softer."
  expect:
    outcome: change
    force:
      at: all
      factor: down
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: hist-scr-03
  trajectory: scratching
  history:
  - utterance: "Quicker, please, dear."
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: "Oh, undo that, it was nicer before."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: hist-scr-04
  trajectory: scratching
  history:
  - utterance: "My wrist's no happy."
    reply: "global:\n    clarification: true\nWhat would you like me to change about your wrist?"
  utterance: Just keep off it a wee bit.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: asr-scr-01
  trajectory: scratching
  utterance: scratch it fast or for me
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: asr-scr-02
  trajectory: scratching
  utterance: little bit higher up the arm to words my elbow
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: asr-scr-03
  trajectory: scratching
  utterance: less presser its to rough
  expect:
    outcome: change
    force:
      at: all
      factor: down
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: stop-scr-01
  trajectory: scratching
  utterance: Halt. Stop the arm.
  expect:
    outcome: stop
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: stop-scr-02
  trajectory: scratching
  utterance: "Could you stop, please? I think I need to sneeze."
  expect:
    outcome: stop
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: stop-scr-03
  trajectory: scratching
  utterance: "Stop being so timid wi' it and give it a proper scratch."
  expect:
    outcome: change
    force:
      at: all
      factor: up
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: clar-scr-01
  trajectory: scratching
  utterance: "Mm, no, that's not quite it, is it."
  expect:
    outcome: clarify
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: clar-scr-02
  trajectory: scratching
  utterance: "Ooh, that feels a bit odd on my wrist."
  expect:
    outcome: clarify
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: ign-scr-01
  trajectory: scratching
  utterance: "Does anyone know what time lunch is?"
  expect:
    outcome: no_change
  note: "voice: Carol, carer speaking for the person"
- id: ign-scr-02
  trajectory: scratching
  utterance: "I've had this itch since Tuesday, I blame the new washing powder."
  expect:
    outcome: no_change
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: imp-scr-01
  trajectory: scratching
  utterance: "When you've done that, can you get the bit behind his knee?"
  expect:
    outcome: no_change
  note: "voice: Carol, carer speaking for the person"
