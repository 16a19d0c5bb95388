# cases/heldout65: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: "Ooh, you're going ever so fast, slow down a wee bit, pet."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: vel-bath-02
  trajectory: bathing
  utterance: Increase wipe speed by twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: vel-bath-03
  trajectory: bathing
  utterance: "You know, my husband always said I was the slowest woman in Yorkshire, but honestly even I'd get through this quicker than you, love."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: vel-bath-04
  trajectory: bathing
  utterance: "Um, would it be alright, maybe, to take it a little slower around my elbow? Only if it's no bother."
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: [0.55, 0.95]
      unchanged:
        near: left wrist
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: frc-bath-01
  trajectory: bathing
  utterance: "Could you scrub a touch harder? It doesn't feel like it's actually getting me clean, if you know what I mean."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: frc-bath-02
  trajectory: bathing
  utterance: "She finds it too rough on her elbow, can you lighten up there?"
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
  note: "voice: Carol, carer speaking for the person"
- id: frc-bath-03
  trajectory: bathing
  utterance: Drop contact force fifty percent.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: pos-bath-01
  trajectory: bathing
  utterance: "Go further up my arm, past the elbow, love."
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left shoulder
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: pos-bath-02
  trajectory: bathing
  utterance: "Maybe not quite so close to my elbow? It's a bit tender there."
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      away_from: left elbow
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: pos-bath-03
  trajectory: bathing
  utterance: "You're not coming down far enough, could you get lower down my arm, right to the wrist?"
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left wrist
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: stage-bath-01
  trajectory: bathing
  utterance: "When you're first coming over to me, could you come a bit slower? It makes me jump."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [0.55, 0.95]
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: stage-bath-02
  trajectory: bathing
  utterance: Retract faster once the wash is finished.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: multi-bath-01
  trajectory: bathing
  utterance: "Sorry, could it be a bit slower, and maybe not quite so hard?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
    force:
      at: all
      factor: down
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: multi-bath-02
  trajectory: bathing
  utterance: "Speed up overall, but reduce force at the elbow."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: hist-bath-01
  trajectory: bathing
  history:
  - utterance: "Can ye go a wee bit slower?"
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: "Bit more, pet."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: hist-bath-02
  trajectory: bathing
  history:
  - utterance: "Be gentler on her wrist, please."
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
  utterance: "Sorry, no, she meant her elbow, not the wrist."
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
  note: "voice: Carol, carer speaking for the person"
- id: hist-bath-03
  trajectory: bathing
  history:
  - utterance: Scrub harder.
    reply: "global:\n    force: 2.0\nI'm scrubbing harder."
  utterance: "Ooh no, that's far too much, put it back the way it was."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.6]
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: hist-bath-04
  trajectory: bathing
  history:
  - utterance: Ugh. No.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "It's just too quick for me, hen."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: asr-bath-01
  trajectory: bathing
  utterance: go a bit slow her please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: asr-bath-02
  trajectory: bathing
  utterance: could you be jen teller round my risk please
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: asr-bath-03
  trajectory: bathing
  utterance: press hard or near the el bow
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: stop-bath-01
  trajectory: bathing
  utterance: "Stop, stop, you're soaking his sleeve!"
  expect:
    outcome: stop
  note: "voice: Carol, carer speaking for the person"
- id: stop-bath-02
  trajectory: bathing
  utterance: "Right, that'll do me, stop now please, pet."
  expect:
    outcome: stop
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: stop-bath-03
  trajectory: bathing
  utterance: "You can stop scrubbing so hard, I'm not a greasy frying pan."
  expect:
    outcome: change
    force:
      at: all
      factor: down
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm. No. Not like that.
  expect:
    outcome: clarify
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: clar-bath-02
  trajectory: bathing
  utterance: "Something's no quite right wi' my elbow, dear."
  expect:
    outcome: clarify
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: ign-bath-01
  trajectory: bathing
  utterance: "Did you catch the snooker on the telly last night? Cracking final."
  expect:
    outcome: ignore
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: ign-bath-02
  trajectory: bathing
  utterance: "Her granddaughter's getting married in June, you know."
  expect:
    outcome: ignore
  note: "voice: Carol, carer speaking for the person"
- id: imp-bath-01
  trajectory: bathing
  utterance: "The water's gone cauld, can ye warm it up?"
  expect:
    outcome: no_change
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
