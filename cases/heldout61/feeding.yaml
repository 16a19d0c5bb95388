# cases/heldout61: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-faster-01
  trajectory: feeding
  utterance: I'll be here till Christmas at this rate. Speed it up, would you?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Walt, chatty American retiree'
- id: vel-feed-tiny-bit-faster-02
  trajectory: feeding
  utterance: I wonder if it could go, um, just a tiny bit quicker?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: Priya, hedges a lot'
- id: vel-feed-halve-03
  trajectory: feeding
  utterance: Halve the feed speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
  note: 'voice: Dev, terse lab engineer'
- id: vel-feed-mouth-slower-04
  trajectory: feeding
  utterance: Can you slow down right at his mouth? He needs time to take it off the spoon.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Ana, carer speaking for her father'
- id: frc-feed-lips-gentler-01
  trajectory: feeding
  utterance: Don't shove the spoon at me lips so hard, love.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: frc-feed-scoop-harder-02
  trajectory: feeding
  utterance: More downforce when scooping, about fifty percent.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: [1.3, 1.6]
      unchanged: {near: mouth}
  note: 'voice: Dev, terse lab engineer'
- id: frc-feed-lighter-03
  trajectory: feeding
  utterance: Lighter touch all round, please. I'm not a tin can you're trying to open.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Walt, chatty American retiree'
- id: pos-feed-closer-mouth-01
  trajectory: feeding
  utterance: He can't quite reach it, could you bring the spoon a bit closer to his mouth?
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: Ana, carer speaking for her father'
- id: pos-feed-away-face-02
  trajectory: feeding
  utterance: Um, it's maybe coming a little too close to my face? Could it stay back a bit?
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: Priya, hedges a lot'
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: Hold it a touch higher, love, I'm having to duck down for it.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: stage-feed-carry-slower-01
  trajectory: feeding
  utterance: When you're bringing it over from the bowl, slow that part down. I've been wearing half of
    it.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
  note: 'voice: Walt, chatty American retiree'
- id: stage-feed-return-faster-02
  trajectory: feeding
  utterance: Return trip to the bowl can be twice as fast.
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: [1.9, 2.1]
      unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]
  note: 'voice: Dev, terse lab engineer'
- id: multi-feed-quicker-lips-gentler-01
  trajectory: feeding
  utterance: Could it maybe go a bit quicker overall, but, um, be gentler when it touches my lips?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: Priya, hedges a lot'
- id: multi-feed-slower-scrape-02
  trajectory: feeding
  utterance: Slow down, love, and ease off on the scooping, you're scraping that bowl something rotten.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: hist-feed-more-01
  trajectory: feeding
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Heck, that's still pokey. Even faster.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Walt, chatty American retiree'
- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - {utterance: 'Could you bring the spoon closer to his mouth?', reply: "mouth:\n    attract: 2.0\nI'm\
      \ bringing the spoon closer to his mouth."}
  utterance: Oh no, that's too close now, put it back how it was.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: Ana, carer speaking for her father'
- id: hist-feed-clar-answer-03
  trajectory: feeding
  history:
  - {utterance: 'Hmm, that''s, um, not quite right.', reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change?"}
  utterance: I think it's, um, it's the speed, it's just a bit slow.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Priya, hedges a lot'
- id: hist-feed-only-bowl-04
  trajectory: feeding
  history:
  - {utterance: Less force., reply: "global:\n    force: 1/2.0\nI'm using less force."}
  utterance: 'Correction: only at the bowl.'
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: up
  note: 'voice: Dev, terse lab engineer'
- id: asr-feed-mouth-01
  trajectory: feeding
  utterance: little closer to the mouse if you would
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: Gerald, speech badly recognised'
- id: asr-feed-slower-02
  trajectory: feeding
  utterance: go slow were with the soon
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Gerald, speech badly recognised'
- id: asr-feed-bowl-03
  trajectory: feeding
  utterance: less presser in the ball
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
  note: 'voice: Gerald, speech badly recognised'
- id: stop-feed-01
  trajectory: feeding
  utterance: Please stop, he's started coughing.
  expect: {outcome: stop}
  note: 'voice: Ana, carer speaking for her father'
- id: stop-feed-02
  trajectory: feeding
  utterance: Hang on, stop now, love, I've still got a mouthful.
  expect: {outcome: stop}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: stop-feed-not-a-stop-03
  trajectory: feeding
  utterance: Stop scraping the bowl so hard, you'll wear a hole in it.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
  note: 'voice: Walt, chatty American retiree'
- id: clar-feed-01
  trajectory: feeding
  utterance: Hmm. Nope. That ain't it.
  expect: {outcome: clarify}
  note: 'voice: Walt, chatty American retiree'
- id: clar-feed-mouth-02
  trajectory: feeding
  utterance: Oh, um, that felt a bit odd near my mouth?
  expect: {outcome: clarify}
  note: 'voice: Priya, hedges a lot'
- id: ign-feed-01
  trajectory: feeding
  utterance: Mm, that's a lovely bit of rice pudding, that.
  expect: {outcome: ignore}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: ign-feed-02
  trajectory: feeding
  utterance: Can someone grab him a napkin from the kitchen?
  expect: {outcome: ignore}
  note: 'voice: Ana, carer speaking for her father'
- id: imp-feed-01
  trajectory: feeding
  utterance: Any chance you could sprinkle a little cinnamon on top?
  expect: {outcome: no_change}
  note: 'voice: Walt, chatty American retiree'
