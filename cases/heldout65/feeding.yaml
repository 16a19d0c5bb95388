# cases/heldout65: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: "Dinnae be in such a hurry wi' the spoon, hen."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: vel-feed-02
  trajectory: feeding
  utterance: "I'm not in a rush, dear, I've got all afternoon, there's no need to come flying at me with it like that."
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: vel-feed-03
  trajectory: feeding
  utterance: "He's a quick eater really, you can bring it a lot faster for him."
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: [1.8, 3.0]
  note: "voice: Carol, carer speaking for the person"
- id: vel-feed-04
  trajectory: feeding
  utterance: Speed times two.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: frc-feed-01
  trajectory: feeding
  utterance: Dinnae jab the spoon at my lips sae hard.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: frc-feed-02
  trajectory: feeding
  utterance: "He says you're barely getting anything on the spoon, press down harder in the bowl."
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: up
      unchanged:
        near: mouth
  note: "voice: Carol, carer speaking for the person"
- id: frc-feed-03
  trajectory: feeding
  utterance: "Perhaps a little less pressure overall? If you don't mind."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: pos-feed-01
  trajectory: feeding
  utterance: "Could you, um, bring it a bit nearer my mouth? I'm having to lean forward."
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: pos-feed-02
  trajectory: feeding
  utterance: "Hold back a bit, you're practically climbing into my mouth with that thing."
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: pos-feed-03
  trajectory: feeding
  utterance: "Hold it a wee bit higher when it gets to me, I'm having to crane down for it."
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: up
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: pos-feed-04
  trajectory: feeding
  utterance: "Lower the spoon two centimetres at the mouth; it's hitting the nose."
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: down
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: stage-feed-01
  trajectory: feeding
  utterance: "Would you maybe bring it up to me a bit slower? The trip to my mouth, I mean."
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: [0.55, 0.95]
      unchanged: [3, 4, 10, 11, 17, 18]
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: stage-feed-02
  trajectory: feeding
  utterance: "Once I've had my mouthful you can whisk the spoon away quicker, no need to dawdle on the way back to the bowl."
  expect:
    outcome: change
    velocity:
      at: [8, 15, 22]
      factor: up
      unchanged: [3, 4, 10, 11, 17, 18]
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: multi-feed-01
  trajectory: feeding
  utterance: Reduce speed and keep farther from the mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at:
        near: mouth
      away_from: mouth
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: multi-feed-02
  trajectory: feeding
  utterance: "Could you be a bit gentler when it gets to my mouth, and honestly you can speed up the scooping, that part takes ages."
  expect:
    outcome: change
    velocity:
      at:
        near: bowl
      factor: up
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: hist-feed-01
  trajectory: feeding
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: And a touch more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
  note: "voice: Raj, terse lab engineer (imperatives, numbers)"
- id: hist-feed-02
  trajectory: feeding
  history:
  - utterance: "Come closer tae my mouth, hen."
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: "Och, too close now, back a wee bit."
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: hist-feed-03
  trajectory: feeding
  history:
  - utterance: "She's not happy with that."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "The spoon's pressing too hard on her lip."
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
  note: "voice: Carol, carer speaking for the person"
- id: asr-feed-01
  trajectory: feeding
  utterance: go slow her when you get near my mouse
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: asr-feed-02
  trajectory: feeding
  utterance: scoop softer in the bowel
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: asr-feed-03
  trajectory: feeding
  utterance: you can go quick her now
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
  note: "voice: Dennis, badly recognised speech (ASR output, no punctuation)"
- id: stop-feed-01
  trajectory: feeding
  utterance: "Stop, hen, I'm full up."
  expect:
    outcome: stop
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: stop-feed-02
  trajectory: feeding
  utterance: "Can you stop please, she needs a drink of water first."
  expect:
    outcome: stop
  note: "voice: Carol, carer speaking for the person"
- id: stop-feed-03
  trajectory: feeding
  utterance: "Stop rushing me, I'm still chewing the last lot!"
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: clar-feed-01
  trajectory: feeding
  utterance: "Oh no, that's not how I like it at all, love."
  expect:
    outcome: clarify
  note: "voice: Bev, chatty Yorkshire woman (long, anecdotal)"
- id: clar-feed-02
  trajectory: feeding
  utterance: "Something about this isn't working for him."
  expect:
    outcome: clarify
  note: "voice: Carol, carer speaking for the person"
- id: ign-feed-01
  trajectory: feeding
  utterance: "Mm, that's lovely apple, that."
  expect:
    outcome: ignore
  note: "voice: Maureen, older Scottish woman (dialect, endearments)"
- id: ign-feed-02
  trajectory: feeding
  utterance: "Sorry, is the telly a bit loud in here or is it just me?"
  expect:
    outcome: no_change
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
- id: imp-feed-01
  trajectory: feeding
  utterance: "Um, could you maybe put a bit of cinnamon on the next spoonful?"
  expect:
    outcome: no_change
  note: "voice: Tom, hedges a lot (um, maybe, sorry)"
