# cases/heldout38: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-half-01
  trajectory: scratching
  utterance: "I don't want to be a pain, but maybe it could go, like, half the speed?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: vel-scr-faster-02
  trajectory: scratching
  utterance: "Get a shift on, pet, that's awful slow for an itch."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-wrist-03
  trajectory: scratching
  utterance: "Reduce speed at the wrist only."
  expect:
    outcome: change
    velocity:
      at:
        near: "left wrist"
      factor: down
      unchanged: [1, 14]
- id: vel-scr-smidge-04
  trajectory: scratching
  utterance: "That's grand, maybe just a smidge quicker."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: "Oh, you'll have to dig in a lot harder than that, it's a real deep itch, the kind you get in winter."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: frc-scr-lighter-02
  trajectory: scratching
  utterance: "That's leaving red marks on him, can you lighten up a bit?"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-scr-firmer-03
  trajectory: scratching
  utterance: "Perhaps, if it's okay, just slightly firmer?"
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: pos-scr-up-01
  trajectory: scratching
  utterance: "Higher up, hen, the itch is more up towards my elbow."
  expect:
    outcome: change
    position:
      at:
        near: "left wrist"
      toward: "left elbow"
- id: pos-scr-away-02
  trajectory: scratching
  utterance: "Could you keep off the actual wrist bone? My watch strap has rubbed it raw, honestly, all week."
  expect:
    outcome: change
    position:
      at:
        near: "left wrist"
      away_from: "left wrist"
- id: pos-scr-up-03
  trajectory: scratching
  utterance: "Move the scratch zone up the forearm."
  expect:
    outcome: change
    position:
      at:
        near: "left wrist"
      toward: "left elbow"
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: "When you're reaching over to him at the beginning, slow it down, he gets nervous."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-leave-02
  trajectory: scratching
  utterance: "When you're done, you can get off quicker, nae bother."
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
- id: multi-scr-01
  trajectory: scratching
  utterance: "Quicker, and dig in harder."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: multi-scr-02
  trajectory: scratching
  utterance: "Um, maybe a little gentler, and, uh, a bit further up my arm too, if possible?"
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at:
        near: "left wrist"
      toward: "left elbow"
- id: hist-scr-more-01
  trajectory: scratching
  history:
  - utterance: "Scratch harder."
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: "Ooh yes, that's the spot, even harder than that!"
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: hist-scr-less-02
  trajectory: scratching
  history:
  - utterance: "Speed up."
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: "Too much. Back off halfway."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-scr-other-03
  trajectory: scratching
  history:
  - utterance: "Move up towards my elbow."
    reply: "left elbow:\n    attract: 2.0\nI'm moving up towards your elbow."
  utterance: "No, the other way, hen, back doon towards the wrist."
  expect:
    outcome: change
    position:
      at:
        near: "left wrist"
      toward: "left wrist"
- id: hist-scr-answer-04
  trajectory: scratching
  history:
  - utterance: "That's not really doing it for him."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "He says it needs to be a bit firmer."
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-scr-harder-01
  trajectory: scratching
  utterance: "can you scratch a bit hard her please"
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-scr-slower-02
  trajectory: scratching
  utterance: "go slow were"
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-scr-elbow-03
  trajectory: scratching
  utterance: "move up to words my elbow"
  expect:
    outcome: change
    position:
      at:
        near: "left wrist"
      toward: "left elbow"
- id: stop-scr-01
  trajectory: scratching
  utterance: "Stop. Right now."
  expect: {outcome: stop}
- id: stop-scr-02
  trajectory: scratching
  utterance: "Oh, stop, please stop, I think my phone's ringing."
  expect: {outcome: stop}
- id: stop-scr-not-03
  trajectory: scratching
  utterance: "He says you can stop being so timid with it, really get in there."
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: clar-scr-01
  trajectory: scratching
  utterance: "Naw, that's no' it."
  expect: {outcome: clarify}
- id: clar-scr-wrist-02
  trajectory: scratching
  utterance: "Hmm, I'm not sure it's quite right around my wrist, somehow?"
  expect: {outcome: clarify}
- id: ign-scr-01
  trajectory: scratching
  utterance: "Did somebody leave the lab door open?"
  expect: {outcome: ignore}
- id: ign-scr-02
  trajectory: scratching
  utterance: "These mosquitoes in the garden have been eating me alive this summer."
  expect: {outcome: ignore}
- id: imp-scr-01
  trajectory: scratching
  utterance: "Could you do the itch on my ankle next?"
  expect: {outcome: no_change}
