# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: feed-vel-01
  trajectory: feeding
  utterance: I'm hungry, can you bring it a bit quicker?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: feed-vel-02
  trajectory: feeding
  utterance: Much slower, I can't keep up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: feed-vel-03
  trajectory: feeding
  utterance: Slow it right down when you get to my mouth.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: feed-vel-04
  trajectory: feeding
  utterance: You could scoop a bit faster.
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: [1.05, 1.8]
      unchanged: {near: mouth}
- id: feed-frc-01
  trajectory: feeding
  utterance: Don't jab the spoon into my lips like that.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: feed-frc-02
  trajectory: feeding
  utterance: Scrape the bowl a bit harder, you're leaving food behind.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: [1.05, 1.8]
      unchanged: {near: mouth}
- id: feed-frc-03
  trajectory: feeding
  utterance: Be gentler with the spoon.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: feed-pos-01
  trajectory: feeding
  utterance: Bring the spoon right up to my mouth, I can't reach it.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: feed-pos-02
  trajectory: feeding
  utterance: Not so close to my face, it makes me flinch.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: feed-pos-03
  trajectory: feeding
  utterance: Just a wee bit nearer my mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: feed-pos-04
  trajectory: feeding
  utterance: Get down closer to the bowl when you're scooping.
  expect:
    outcome: change
    position:
      at: {near: bowl}
      toward: bowl
- id: feed-stage-01
  trajectory: feeding
  utterance: Slow down on the way up to my mouth so it doesn't spill.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
- id: feed-stage-02
  trajectory: feeding
  utterance: You can go back down to the bowl a bit faster.
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: [1.05, 1.8]
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]
- id: feed-stage-03
  trajectory: feeding
  utterance: At the very start, come over more slowly.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]
- id: feed-multi-01
  trajectory: feeding
  utterance: Faster, and not so close to my mouth.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: mouth}
      away_from: mouth
- id: feed-multi-02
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
- id: feed-multi-03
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
- id: feed-hist-01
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
- id: feed-hist-02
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
- id: feed-hist-03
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
- id: feed-asr-01
  trajectory: feeding
  utterance: bring it closer to my mouse
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: feed-asr-02
  trajectory: feeding
  utterance: slow down your going to fast
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: feed-asr-03
  trajectory: feeding
  utterance: less forced on my lips
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: feed-stop-01
  trajectory: feeding
  utterance: Stop, I've got a mouthful.
  expect: {outcome: stop}
- id: feed-stop-02
  trajectory: feeding
  utterance: Please stop, I'm full.
  expect: {outcome: stop}
- id: feed-stop-03
  trajectory: feeding
  utterance: Stop for a sec, I need to swallow.
  expect: {outcome: stop}
- id: feed-stop-04
  trajectory: feeding
  utterance: Stop coming at me so quickly.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: feed-clar-01
  trajectory: feeding
  utterance: Hmm, that's awkward.
  expect: {outcome: clarify}
- id: feed-clar-02
  trajectory: feeding
  utterance: I don't like how it comes to my mouth.
  expect: {outcome: clarify}
- id: feed-clar-03
  trajectory: feeding
  utterance: Can you change that?
  expect: {outcome: clarify}
- id: feed-ign-01
  trajectory: feeding
  utterance: This applesauce is delicious.
  expect: {outcome: ignore}
- id: feed-ign-02
  trajectory: feeding
  utterance: Mum always made it with cinnamon.
  expect: {outcome: ignore}
- id: feed-imp-01
  trajectory: feeding
  utterance: Can you warm the food up a bit?
  expect: {outcome: no_change}
- id: feed-imp-02
  trajectory: feeding
  utterance: Give me a sip of tea next.
  expect: {outcome: no_change}
