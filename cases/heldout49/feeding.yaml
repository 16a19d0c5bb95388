# cases/heldout49: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-faster-01
  trajectory: feeding
  utterance: Buddy, at this rate my soup's gonna be cold before it gets to me. Speed it up!
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Hank (chatty American)'
- id: vel-feed-slight-02
  trajectory: feeding
  utterance: Could you perhaps go just slightly quicker? Only if it's safe.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: Fiona (hedges a lot)'
- id: vel-feed-triple-03
  trajectory: feeding
  utterance: Set speed to three times current.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.8, 3.1]
  note: 'voice: Raj (terse lab engineer)'
- id: vel-feed-mouth-04
  trajectory: feeding
  utterance: Go nice and slow when you get near his mouth, he's got a sore tooth.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: You're jabbing that spoon at me lips, love, go softer.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Edna (older Yorkshire woman)'
- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: You're barely scraping the bowl, you're leaving half the rice behind, press down more when you scoop.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
  note: 'voice: Hank (chatty American)'
- id: frc-feed-third-03
  trajectory: feeding
  utterance: Cut the contact force by about a third.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
  note: 'voice: Raj (terse lab engineer)'
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: Bring it right in to my mouth, I cannae reach it like that.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: Dougie (older Scot, often misrecognised)'
- id: pos-feed-deeper-02
  trajectory: feeding
  utterance: Um, when you scoop, could you maybe go a little deeper into the bowl? You're only getting the top.
  expect:
    outcome: change
    position:
      at: {near: bowl}
      toward: bowl
  note: 'voice: Fiona (hedges a lot)'
- id: pos-feed-lower-03
  trajectory: feeding
  utterance: Can you hold the spoon a little lower when you're at her mouth? She can't tip her head up.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: down
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: stage-feed-trip-01
  trajectory: feeding
  utterance: The long haul from the bowl up to my face, you can totally hustle on that part, just take it easy right at my mouth.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: up
      unchanged: &id001 [3, 4, 7, 10, 11, 14, 17, 18, 21]
  note: 'voice: Hank (chatty American)'
- id: stage-feed-return-02
  trajectory: feeding
  utterance: 'Return leg to the bowl: slower.'
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: down
      unchanged: *id001
  note: 'voice: Raj (terse lab engineer)'
- id: multi-feed-01
  trajectory: feeding
  utterance: Quicker, love, but mind you don't shove it at me lips so hard.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Edna (older Yorkshire woman)'
- id: multi-feed-02
  trajectory: feeding
  utterance: Maybe a little slower overall, and, um, perhaps not quite so close to my mouth?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: Fiona (hedges a lot)'
- id: hist-feed-more-01
  trajectory: feeding
  history:
  - {utterance: 'Can you speed up a bit?', reply: "global:\n    velocity: 1.5\nI'm speeding up a bit."}
  utterance: Yeah, that's better, but you could still go a little bit quicker honestly.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
  note: 'voice: Hank (chatty American)'
- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - {utterance: Double speed., reply: "global:\n    velocity: 2.0\nI'm doubling the speed."}
  utterance: Revert that. Previous speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
  note: 'voice: Raj (terse lab engineer)'
- id: hist-feed-clar-03
  trajectory: feeding
  history:
  - {utterance: She's not happy with that., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: She says it's taking forever to reach her.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: up
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: hist-feed-meant-04
  trajectory: feeding
  history:
  - {utterance: Slow down at my mouth., reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down at your mouth."}
  utterance: Naw, I meant slow down in the bowl, no at my mouth.
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: down
  note: 'voice: Dougie (older Scot, often misrecognised)'
- id: asr-feed-mount-01
  trajectory: feeding
  utterance: don't put it so far in my mount
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: mouth'
- id: asr-feed-quick-02
  trajectory: feeding
  utterance: you can go a bit quick her
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: quicker'
- id: asr-feed-bowel-03
  trajectory: feeding
  utterance: scoop harder in the bowel
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: bowl'
- id: stop-feed-01
  trajectory: feeding
  utterance: Oh, sorry, could you stop? I think I'm going to cough.
  expect: {outcome: stop}
  note: 'voice: Fiona (hedges a lot)'
- id: stop-feed-02
  trajectory: feeding
  utterance: Stop, stop, I've got a bit of gristle.
  expect: {outcome: stop}
  note: 'voice: Dougie (older Scot, often misrecognised)'
- id: stop-feed-notstop-03
  trajectory: feeding
  utterance: Can you stop coming so close to my face? Just hang back a little.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: Hank (chatty American)'
- id: clar-feed-01
  trajectory: feeding
  utterance: Eeh, I don't know about this.
  expect: {outcome: clarify}
  note: 'voice: Edna (older Yorkshire woman)'
- id: clar-feed-02
  trajectory: feeding
  utterance: Something's not right at the mouth end.
  expect: {outcome: clarify}
  note: 'voice: Raj (terse lab engineer)'
- id: ign-feed-01
  trajectory: feeding
  utterance: This is his favourite, the leek and potato.
  expect: {outcome: ignore}
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: ign-feed-02
  trajectory: feeding
  utterance: Mmm, now that is some good chowder.
  expect: {outcome: ignore}
  note: 'voice: Hank (chatty American)'
- id: imp-feed-01
  trajectory: feeding
  utterance: Could you possibly blow on it first? It looks a bit hot.
  expect: {outcome: no_change}
  note: 'voice: Fiona (hedges a lot)'
