# cases/heldout8: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: I'm starving, can you get the spoon to me a lot quicker?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-feed-02
  trajectory: feeding
  utterance: Slightly faster would suit me fine.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-feed-03
  trajectory: feeding
  utterance: Could you slow the whole thing down, I'm still chewing.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-feed-04
  trajectory: feeding
  utterance: Speed it up by about thirty percent, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.35]
- id: frc-feed-01
  trajectory: feeding
  utterance: You're jabbing the spoon into my lips, not so hard.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-02
  trajectory: feeding
  utterance: Scrape the bottom of the bowl a bit harder, there's plenty left in there.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: frc-feed-03
  trajectory: feeding
  utterance: You're scraping that bowl like mad, lighter touch please.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: frc-feed-04
  trajectory: feeding
  utterance: Use a little less force all round, it's a bit clumsy.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: pos-feed-01
  trajectory: feeding
  utterance: Bring the spoon a tad nearer my mouth, I have to lean right forward.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: Whoa, not so close to my face with that spoon.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-03
  trajectory: feeding
  utterance: Can you hold it back a little from my mouth, give me room to take it myself.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-04
  trajectory: feeding
  utterance: The spoon's stopping short, right up to my lips please.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: stage-feed-01
  trajectory: feeding
  utterance: On the way up to my mouth could you go a bit slower so nothing spills?
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: {near: bowl}
- id: stage-feed-02
  trajectory: feeding
  utterance: Once I've taken the food you can whip the spoon back to the bowl faster.
  expect:
    outcome: change
    velocity:
      at: [8, 9, 15, 16, 22]
      factor: up
      unchanged: {near: mouth}
- id: stage-feed-03
  trajectory: feeding
  utterance: When you're all done and going back, there's no need to dawdle.
  expect:
    outcome: change
    velocity:
      at: [23]
      factor: up
      unchanged: {near: mouth}
- id: multi-feed-01
  trajectory: feeding
  utterance: Faster please, and not quite so close to my mouth.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: mouth}
      away_from: mouth
- id: multi-feed-02
  trajectory: feeding
  utterance: Go gentler at my lips but quicker everywhere else.
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: up
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: hist-feed-01
  trajectory: feeding
  history:
  - utterance: Can you speed up a bit?
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Even faster than that, I'm ravenous.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: hist-feed-02
  trajectory: feeding
  history:
  - utterance: Closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm moving closer to your mouth."
  utterance: Mm, I preferred it before, can you change it back?
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: hist-feed-03
  trajectory: feeding
  history:
  - utterance: This isn't really working for me.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's the speed, it's all a bit slow.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-feed-01
  trajectory: feeding
  utterance: closer to my mouse please i can't reach
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: asr-feed-02
  trajectory: feeding
  utterance: can you go fast or with the spoon
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-feed-03
  trajectory: feeding
  utterance: slow down a bit it's spill in
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop! I need to cough.
  expect: {outcome: stop}
- id: stop-feed-02
  trajectory: feeding
  utterance: Okay robot, stop please, I'm full.
  expect: {outcome: stop}
- id: stop-feed-03
  trajectory: feeding
  utterance: Could you stop dawdling with the spoon, I'm hungry.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: stop-feed-04
  trajectory: feeding
  utterance: You can stop being so timid in the bowl, press the spoon in properly.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: clar-feed-01
  trajectory: feeding
  utterance: Hmm, that's not how my daughter does it.
  expect: {outcome: clarify}
- id: clar-feed-02
  trajectory: feeding
  utterance: Something about the way it comes to my mouth is off.
  expect: {outcome: clarify}
- id: ign-feed-01
  trajectory: feeding
  utterance: This soup is lovely, is it leek and potato?
  expect: {outcome: ignore}
- id: imp-feed-01
  trajectory: feeding
  utterance: Could you pop a bit more salt in there for me?
  expect: {outcome: no_change}
