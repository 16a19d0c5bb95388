# cases/heldout18: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-ages-01
  trajectory: feeding
  utterance: It's taking ages, could you hurry up a bit?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: vel-feed-fifty-percent-02
  trajectory: feeding
  utterance: Can you go about fifty percent faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.45, 1.55]
- id: vel-feed-starving-03
  trajectory: feeding
  utterance: Much quicker, please, I'm starving.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-feed-bowl-spilling-04
  trajectory: feeding
  utterance: Take it slower when you're getting the food out of the bowl, you're spilling it.
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: frc-feed-lip-01
  trajectory: feeding
  utterance: You're pushing the spoon into my lip too hard.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: Scoop a bit firmer, you're leaving half of it in the bowl.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: pos-feed-reach-01
  trajectory: feeding
  utterance: I can't quite reach, bring it a little nearer to my mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-too-close-02
  trajectory: feeding
  utterance: You're too close to my face, keep back a bit.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-carer-lean-03
  trajectory: feeding
  utterance: He can't lean forward, bring the spoon right up to his mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: stage-feed-to-mouth-01
  trajectory: feeding
  utterance: Take your time bringing it up to my mouth, no rush.
  expect:
    outcome: change
    velocity:
      at: &id001 [6, 13, 20]
      factor: down
      unchanged: &id002 [3, 4, 10, 11, 17, 18]
- id: stage-feed-away-02
  trajectory: feeding
  utterance: When you take the spoon away from me you can go a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [8, 15, 22]
      factor: [1.05, 1.6]
      unchanged: [3, 4, 6, 10, 11, 13, 17, 18, 20]
- id: multi-feed-quicker-closer-01
  trajectory: feeding
  utterance: Go quicker and bring the spoon a touch closer to my mouth.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: mouth}
      toward: mouth
- id: multi-feed-slow-scrape-02
  trajectory: feeding
  utterance: Slow down a bit, and you don't need to scrape the bowl that hard.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: multi-feed-lips-way-up-03
  trajectory: feeding
  utterance: Gentler against my lips, and a little slower on the way up to my mouth.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
    velocity:
      at: *id001
      factor: [0.6, 0.95]
      unchanged: *id002
- id: hist-feed-little-more-01
  trajectory: feeding
  history:
  - {utterance: 'Faster, please.', reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Ooh, a little more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: hist-feed-meant-bowl-02
  trajectory: feeding
  history:
  - {utterance: Slow down near my mouth., reply: "mouth:\n    velocity: 1/2.0\nI'll slow down near your mouth."}
  utterance: No, sorry, I meant when you're scooping from the bowl.
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: down
- id: hist-feed-too-close-now-03
  trajectory: feeding
  history:
  - {utterance: 'Can you bring it closer to my mouth?', reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."}
  utterance: That's a bit too close now, back off slightly.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: hist-feed-back-to-start-04
  trajectory: feeding
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  - {utterance: More., reply: "global:\n    velocity: 1.5\nI'm going even faster."}
  utterance: Too much, put it back how it was at the beginning.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.3, 0.4]
- id: hist-feed-clarify-answer-05
  trajectory: feeding
  history:
  - {utterance: I don't like how that feels., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's all just too fast for me.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: can you bring the spoon in closer to my mouse please
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: asr-feed-way-to-fast-02
  trajectory: feeding
  utterance: your going way to fast for me
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: asr-feed-bowel-03
  trajectory: feeding
  utterance: slow down when you scoop from the bowel
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: stop-feed-cough-01
  trajectory: feeding
  utterance: Stop, stop, I think I'm going to cough.
  expect: {outcome: stop}
- id: stop-feed-face-02
  trajectory: feeding
  utterance: Stop coming right up in my face like that.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: stop-feed-rushing-03
  trajectory: feeding
  utterance: Stop rushing me, I'm still chewing.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: clar-feed-awkward-01
  trajectory: feeding
  utterance: Hmm, that's a bit awkward.
  expect: {outcome: clarify}
- id: clar-feed-not-comfy-02
  trajectory: feeding
  utterance: I'm not comfortable with how you're doing that.
  expect: {outcome: clarify}
- id: ign-feed-soup-01
  trajectory: feeding
  utterance: Mm, this soup is lovely.
  expect: {outcome: ignore}
- id: imp-feed-warm-soup-01
  trajectory: feeding
  utterance: Could you warm the soup up a bit? It's gone cold.
  expect: {outcome: no_change}
