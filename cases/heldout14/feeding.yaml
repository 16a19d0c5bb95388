# cases/heldout14: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-shovel-01
  trajectory: feeding
  utterance: You're shovelling it in, slow right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-feed-touch-02
  trajectory: feeding
  utterance: Could you move the spoon a touch faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-feed-three-03
  trajectory: feeding
  utterance: Go three times as fast, I'm starving.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 2.8
      - 3.05
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: You're pushing the spoon against my lips too hard.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: pos-feed-reach-01
  trajectory: feeding
  utterance: Bring it a little closer, I can't quite reach.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-face-02
  trajectory: feeding
  utterance: You're coming too near my face, back off a bit.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-rightup-03
  trajectory: feeding
  utterance: Hold the spoon right up to my mouth, love.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: stage-feed-toward-01
  trajectory: feeding
  utterance: On the way up to my mouth, go slower, you're spilling it.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
      unchanged:
      - 8
      - 15
      - 22
- id: stage-feed-back-02
  trajectory: feeding
  utterance: You can go faster when you go back to the bowl.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      - 22
      factor: up
      unchanged:
      - 6
      - 13
      - 20
- id: multi-feed-slow-closer-01
  trajectory: feeding
  utterance: Slower, and bring it nearer to my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at:
        near: mouth
      toward: mouth
- id: multi-feed-scrape-02
  trajectory: feeding
  utterance: Slow down, and don't scrape the bowl so hard.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: hist-feed-backoff-01
  trajectory: feeding
  history:
  - utterance: Come closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: That's too close now, back off a little.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: hist-feed-slower-02
  trajectory: feeding
  history:
  - utterance: Slower please.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: A wee bit slower still.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-feed-clarify-03
  trajectory: feeding
  history:
  - utterance: Ugh, no.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's all going far too quickly.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: slow down when you get near my mouse
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
  note: 'ASR: mouth'
- id: asr-feed-fastor-02
  trajectory: feeding
  utterance: can you go a bit fast or with the spoon
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
  note: 'ASR: faster'
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop, I'm full up now.
  expect:
    outcome: stop
- id: stop-feed-02
  trajectory: feeding
  utterance: Stop a minute, I need to swallow.
  expect:
    outcome: stop
- id: stop-feed-03
  trajectory: feeding
  utterance: No more, please stop.
  expect:
    outcome: stop
- id: stop-feed-notstop-04
  trajectory: feeding
  utterance: You can stop rushing me, I've got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-feed-01
  trajectory: feeding
  utterance: Oh no, not like that, pet.
  expect:
    outcome: clarify
- id: clar-feed-02
  trajectory: feeding
  utterance: Well, that's awkward.
  expect:
    outcome: clarify
- id: clar-feed-03
  trajectory: feeding
  utterance: Hmm, I'm not comfortable with how you're doing that.
  expect:
    outcome: clarify
- id: ign-feed-01
  trajectory: feeding
  utterance: This apple sauce is lovely, did you make it?
  expect:
    outcome: ignore
- id: imp-feed-01
  trajectory: feeding
  utterance: Can I have some custard instead?
  expect:
    outcome: no_change
