# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: I'm hungry, can you bring it a bit quicker?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-feed-02
  trajectory: feeding
  utterance: Much slower, I can't keep up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-feed-03
  trajectory: feeding
  utterance: Slow it right down when you get to my mouth.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: vel-feed-04
  trajectory: feeding
  utterance: You could scoop a bit faster.
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: [1.05, 1.8]
      unchanged: {near: mouth}
- id: frc-feed-01
  trajectory: feeding
  utterance: Don't jab the spoon into my lips like that.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-02
  trajectory: feeding
  utterance: Scrape the bowl a bit harder, you're leaving food behind.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: [1.05, 1.8]
      unchanged: {near: mouth}
- id: frc-feed-03
  trajectory: feeding
  utterance: Be gentler with the spoon.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: pos-feed-01
  trajectory: feeding
  utterance: Bring the spoon right up to my mouth, I can't reach it.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: Not so close to my face, it makes me flinch.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-03
  trajectory: feeding
  utterance: Just a wee bit nearer my mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-04
  trajectory: feeding
  utterance: Get down closer to the bowl when you're scooping.
  expect:
    outcome: change
    position:
      at: {near: bowl}
      toward: bowl
- id: stage-feed-01
  trajectory: feeding
  utterance: Slow down on the way up to my mouth so it doesn't spill.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-02
  trajectory: feeding
  utterance: You can go back down to the bowl a bit faster.
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: [1.05, 1.8]
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]
- id: stage-feed-03
  trajectory: feeding
  utterance: At the very start, come over more slowly.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]
- id: multi-feed-01
  trajectory: feeding
  utterance: Faster, and not so close to my mouth.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: mouth}
      away_from: mouth
- id: multi-feed-02
  trajectory: feeding
  utterance: Slower and gentler when you're near my mouth, love.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: multi-feed-03
  trajectory: feeding
  utterance: Scoop more gently and bring it closer to my mouth.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
    position:
      at: {near: mouth}
      toward: mouth
- id: hist-feed-01
  trajectory: feeding
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Undo that, it was fine before.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
- id: hist-feed-02
  trajectory: feeding
  history:
  - utterance: Closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm moving closer to your mouth."
  utterance: Ooh, even closer than that.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: hist-feed-03
  trajectory: feeding
  history:
  - utterance: Slower near my mouth.
    reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."
  utterance: Yes, a tiny bit more of that.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: asr-feed-01
  trajectory: feeding
  utterance: bring it closer to my mouse
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: asr-feed-02
  trajectory: feeding
  utterance: slow down your going to fast
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-feed-03
  trajectory: feeding
  utterance: less forced on my lips
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop, I've got a mouthful.
  expect: {outcome: stop}
- id: stop-feed-02
  trajectory: feeding
  utterance: Please stop, I'm full.
  expect: {outcome: stop}
- id: stop-feed-03
  trajectory: feeding
  utterance: Stop for a sec, I need to swallow.
  expect: {outcome: stop}
- id: stop-feed-04
  trajectory: feeding
  utterance: Stop coming at me so quickly.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: clar-feed-01
  trajectory: feeding
  utterance: Hmm, that's awkward.
  expect: {outcome: clarify}
- id: clar-feed-02
  trajectory: feeding
  utterance: I don't like how it comes to my mouth.
  expect: {outcome: clarify}
- id: clar-feed-03
  trajectory: feeding
  utterance: Can you change that?
  expect: {outcome: clarify}
- id: ign-feed-01
  trajectory: feeding
  utterance: This applesauce is delicious.
  expect: {outcome: ignore}
- id: ign-feed-02
  trajectory: feeding
  utterance: Mum always made it with cinnamon.
  expect: {outcome: ignore}
- id: imp-feed-01
  trajectory: feeding
  utterance: Can you warm the food up a bit?
  expect: {outcome: no_change}
- id: imp-feed-02
  trajectory: feeding
  utterance: Give me a sip of tea next.
  expect: {outcome: no_change}
