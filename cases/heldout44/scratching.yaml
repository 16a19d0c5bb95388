# cases/heldout44: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-faster-01
  trajectory: scratching
  utterance: "Dad says you can go a good bit quicker, he's getting bored."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-halve-02
  trajectory: scratching
  utterance: "Halve the scratching speed."
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: [0.4, 0.75]
- id: vel-scr-slower-03
  trajectory: scratching
  utterance: "Slow it right down, love, you're going like the clappers."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.3, 0.6]
- id: vel-scr-faster-04
  trajectory: scratching
  utterance: "I think, maybe, it could possibly go a little bit faster? If that's okay?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.7]
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: "Dig in there a little harder, man, it's itching like crazy."
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [1.05, 1.8]
- id: frc-scr-lighter-02
  trajectory: scratching
  utterance: "Sorry, it's, um, it's just a bit scratchy? Could it be a bit lighter maybe?"
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [0.5, 0.97]
- id: frc-scr-fifty-03
  trajectory: scratching
  utterance: "Force up by fifty percent."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.4, 1.6]
- id: pos-scr-up-01
  trajectory: scratching
  utterance: "A bit further up, love, the itch is higher up me arm than that."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-away-02
  trajectory: scratching
  utterance: "He'd rather you weren't right on the wrist bone, can you keep off it a little?"
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-scr-toward-03
  trajectory: scratching
  utterance: "Get in closer to the wrist, you're kinda missing the spot."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: pos-scr-middle-04
  trajectory: scratching
  utterance: "Um, could it maybe go a tiny bit further up? Like more towards the middle of my forearm?"
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: "Take your time coming over to me arm, love, you give me a fright whizzing in like that."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-retract-02
  trajectory: scratching
  utterance: "Retract faster after the last stroke."
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
- id: multi-scr-01
  trajectory: scratching
  utterance: "Faster and harder, c'mon, really get in there."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: multi-scr-02
  trajectory: scratching
  utterance: "He'd like it a little slower, and a bit firmer as well, please."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.97]
    force:
      at: all
      factor: [1.05, 1.8]
- id: hist-scr-answer-01
  trajectory: scratching
  history:
  - utterance: "Hmm, that's not quite it."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "Oh, sorry, I mean, it's just a little too rough, I think?"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.5, 0.97]
- id: hist-scr-more-02
  trajectory: scratching
  history:
  - utterance: "Go a bit faster, would ya?"
    reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
  utterance: "Yeah, more of that."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: hist-scr-less-03
  trajectory: scratching
  history:
  - utterance: "Harder, love, I can hardly feel it."
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: "Ooh, not quite that much, love."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.97]
- id: asr-scr-01
  trajectory: scratching
  utterance: "can you scratch hard her please"
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'ASR of: harder'
- id: asr-scr-02
  trajectory: scratching
  utterance: "its to fast slowdown a bet"
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'ASR of: it''s too fast, slow down a bit'
- id: asr-scr-03
  trajectory: scratching
  utterance: "could you move away from my rest a little"
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'ASR of: wrist'
- id: stop-scr-01
  trajectory: scratching
  utterance: "Okay okay, stop, that's good, thanks buddy."
  expect: {outcome: stop}
- id: stop-scr-02
  trajectory: scratching
  utterance: "Please stop, he's had enough."
  expect: {outcome: stop}
- id: stop-scr-notstop-03
  trajectory: scratching
  utterance: "Ooh, don't stop, love, that's grand, that is."
  expect: {outcome: no_change}
- id: clar-scr-01
  trajectory: scratching
  utterance: "Hmm, I'm not sure, it just feels a bit... odd?"
  expect: {outcome: clarify}
- id: clar-scr-02
  trajectory: scratching
  utterance: "Not right. Adjust it."
  expect: {outcome: clarify}
- id: ign-scr-01
  trajectory: scratching
  utterance: "Our Julie's bringing the little 'un round later."
  expect: {outcome: ignore}
- id: ign-scr-02
  trajectory: scratching
  utterance: "Oh, sorry, that was just my phone buzzing."
  expect: {outcome: ignore}
- id: imp-scr-01
  trajectory: scratching
  utterance: "Scratch my ankle instead, that's the one that's really itching."
  expect: {outcome: no_change}
