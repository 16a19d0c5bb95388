# cases/heldout64: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-slower-01
  trajectory: feeding
  utterance: Hold your horses, love, I've not even swallowed the last lot.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: vel-feed-faster-02
  trajectory: feeding
  utterance: Bump the feed rate up twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
  note: 'voice: Raj (terse lab engineer)'
- id: vel-feed-faster-03
  trajectory: feeding
  utterance: Oh my goodness, I could've had three courses by now, you can go a whole lot faster, really.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
  note: 'voice: Brenda (chatty, American)'
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: Don't push the spoon so hard against his lips, he's got a cold sore.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Marisol (carer speaking for a parent)'
- id: frc-feed-bowl-02
  trajectory: feeding
  utterance: Um, I think you're maybe not scraping the bowl enough? Could you press a bit more in the bowl?
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: [1.05, 1.6]
      unchanged: {near: mouth}
  note: 'voice: Theo (hedges a lot)'
- id: frc-feed-gentler-03
  trajectory: feeding
  utterance: You're a bit heavy-handed with that spoon, love.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: pos-feed-closer-mouth-01
  trajectory: feeding
  utterance: Can you bring it in closer to my mouth? I have to lean way forward to reach it.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: Brenda (chatty, American)'
- id: pos-feed-away-mouth-02
  trajectory: feeding
  utterance: Too close to the face. Back off from the mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: Raj (terse lab engineer)'
- id: pos-feed-lower-03
  trajectory: feeding
  utterance: Could you maybe hold the spoon a little lower when it's at my face? I sort of have to duck my chin.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: down
  note: 'voice: Theo (hedges a lot)'
- id: stage-feed-to-mouth-01
  trajectory: feeding
  utterance: On the way up to his mouth, go slower, he gets nervous when it comes at him.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
  note: 'voice: Marisol (carer speaking for a parent)'
- id: stage-feed-return-02
  trajectory: feeding
  utterance: Going back down to the bowl you can hurry up, honestly, it's only the coming-at-me part I care about.
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: up
      unchanged: &id001 [3, 4, 7, 10, 11, 14, 17, 18, 21]
  note: 'voice: Brenda (chatty, American)'
- id: stage-feed-start-03
  trajectory: feeding
  utterance: 'Initial approach to the bowl: faster.'
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: *id001
  note: 'voice: Raj (terse lab engineer)'
- id: multi-feed-slow-lips-01
  trajectory: feeding
  utterance: Slow down, love, and don't be so rough on me lips.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: multi-feed-closer-slower-02
  trajectory: feeding
  utterance: Um, a bit closer to my mouth maybe, and, er, slightly slower as well?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: Theo (hedges a lot)'
- id: hist-feed-middle-01
  trajectory: feeding
  history:
  - {utterance: 'Slow down, please.', reply: "global:\n    velocity: 1/2.0\nI'm slowing down."}
  utterance: Oh, now that's too slow, can we meet somewhere in the middle?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.1, 1.95]
  note: 'voice: Brenda (chatty, American)'
- id: hist-feed-more-closer-02
  trajectory: feeding
  history:
  - {utterance: 'Could you come closer to my mouth?', reply: "mouth:\n    attract: 2.0\nI'm bringing the spoon closer to your mouth."}
  utterance: Um, a little more, sorry.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: Theo (hedges a lot)'
- id: hist-feed-forget-03
  trajectory: feeding
  history:
  - {utterance: Lighter on his lips., reply: "mouth:\n    force: 1/2.0\nI'll be gentler at his mouth."}
  utterance: Forget I said that, he wants it how it was.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: [1.3, 2.1]
      unchanged: {near: bowl}
  note: 'voice: Marisol (carer speaking for a parent)'
- id: hist-feed-clar-answer-04
  trajectory: feeding
  history:
  - {utterance: 'Nay, not like that.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: You're shoving it at me too quick, love.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: asr-feed-mouth-01
  trajectory: feeding
  utterance: bring the spoon a bit closer to my mouse please
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: Walt (badly recognised speech, ASR output)'
- id: asr-feed-slower-02
  trajectory: feeding
  utterance: could you go slow a please im still chewing
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Walt (badly recognised speech, ASR output)'
- id: asr-feed-lips-03
  trajectory: feeding
  utterance: be soft her on his lips please
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Marisol (carer speaking for a parent)'
- id: stop-feed-explicit-01
  trajectory: feeding
  utterance: Wait wait wait, stop, I've got to sneeze!
  expect: {outcome: stop}
  note: 'voice: Brenda (chatty, American)'
- id: stop-feed-explicit-02
  trajectory: feeding
  utterance: Sorry, um, could you please stop for a moment?
  expect: {outcome: stop}
  note: 'voice: Theo (hedges a lot)'
- id: stop-feed-notstop-03
  trajectory: feeding
  utterance: Stop coming so close to me face, love.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: clar-feed-01
  trajectory: feeding
  utterance: Hmm, no, that's not how I like it at all.
  expect: {outcome: clarify}
  note: 'voice: Brenda (chatty, American)'
- id: clar-feed-mouth-02
  trajectory: feeding
  utterance: Mouth approach is off.
  expect: {outcome: clarify}
  note: 'voice: Raj (terse lab engineer)'
- id: ign-feed-01
  trajectory: feeding
  utterance: Oh, this applesauce is actually really nice.
  expect: {outcome: ignore}
  note: 'voice: Theo (hedges a lot)'
- id: ign-feed-02
  trajectory: feeding
  utterance: Dad, Auntie Rosa rang, she says hello.
  expect: {outcome: ignore}
  note: 'voice: Marisol (carer speaking for a parent)'
- id: imp-feed-01
  trajectory: feeding
  utterance: Could you stir a spoonful of sugar in that, love? It's ever so sharp.
  expect: {outcome: no_change}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
