# cases/heldout63: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: You can go a fair bit quicker, he's hungry and he won't choke.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: voice TOM
- id: vel-feed-02
  trajectory: feeding
  utterance: Speed times two point five.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.4, 2.6]
  note: voice RAJ
- id: vel-feed-03
  trajectory: feeding
  utterance: I'll be sat here while Christmas at this rate, shift yourself.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: voice MAG
- id: vel-feed-04
  trajectory: feeding
  utterance: Could you, maybe, go slower right when it's at my mouth? Just so I can, um, get it.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: voice PRI
- id: frc-feed-01
  trajectory: feeding
  utterance: You're clanking that spoon on the bottom of the bowl something awful, lighter touch please.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
  note: voice BEV
- id: frc-feed-02
  trajectory: feeding
  utterance: 'Mouth contact force: cut by half.'
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: [0.4, 0.8]
      unchanged: {near: bowl}
  note: voice RAJ
- id: frc-feed-03
  trajectory: feeding
  utterance: Put a bit more welly into it at t'bowl, love, you're hardly getting owt.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
  note: voice MAG
- id: pos-feed-01
  trajectory: feeding
  utterance: Bring it right up to her lips, she can't lean forward.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: voice TOM
- id: pos-feed-02
  trajectory: feeding
  utterance: Whoa, not so close to my face, honey, you nearly got my nose!
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: voice BEV
- id: pos-feed-03
  trajectory: feeding
  utterance: Could it, um, come up a little higher when it gets to me? It's sort of at my chin.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
  note: voice PRI
- id: stage-feed-01
  trajectory: feeding
  utterance: Tek it slower when you're bringing it up to me mouth, I don't want it all down me front.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
  note: voice MAG
- id: stage-feed-02
  trajectory: feeding
  utterance: 'Return leg from mouth to bowl: speed up 2x.'
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: [1.8, 2.2]
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]
  note: voice RAJ
- id: multi-feed-01
  trajectory: feeding
  utterance: Go a little quicker overall, but when you're at my mouth don't push so hard against my teeth, they're sensitive.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: voice BEV
- id: multi-feed-02
  trajectory: feeding
  utterance: Slower scooping in the bowl, and come in closer to his mouth.
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
    position:
      at: {near: mouth}
      toward: mouth
  note: voice TOM
- id: hist-feed-01
  trajectory: feeding
  history:
  - {utterance: Go a bit faster., reply: "global:\n    velocity: 1.5\nI'm going a bit faster."}
  utterance: Aye, a bit more o' that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
  note: voice MAG
- id: hist-feed-02
  trajectory: feeding
  history:
  - {utterance: Come closer to my mouth., reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."}
  utterance: Scrap that last tweak, put the path back.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: voice RAJ
- id: hist-feed-03
  trajectory: feeding
  history:
  - {utterance: That's no good., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: Oh, it's just that it takes an age to get here from the bowl!
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: up
  note: voice BEV
- id: hist-feed-04
  trajectory: feeding
  history:
  - {utterance: Slower near my mouth., reply: "mouth:\n    velocity: 1/2.0\nI'll go slower near your mouth."}
  utterance: Oh, I think, um, that was maybe the wrong way round? Faster there, not slower.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: up
      unchanged: {near: bowl}
  note: voice PRI
- id: asr-feed-01
  trajectory: feeding
  utterance: bring this spoon closure to my mouse please
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: voice WAL
- id: asr-feed-02
  trajectory: feeding
  utterance: go fast her with the spoon
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: voice WAL
- id: asr-feed-03
  trajectory: feeding
  utterance: less pressure in the bowel
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
  note: voice WAL
- id: stop-feed-01
  trajectory: feeding
  utterance: Wait wait, stop, I need to cough!
  expect: {outcome: stop}
  note: voice BEV
- id: stop-feed-02
  trajectory: feeding
  utterance: Please stop, he's shaking his head.
  expect: {outcome: stop}
  note: voice TOM
- id: stop-feed-03
  trajectory: feeding
  utterance: Stop overshooting at the mouth. Hold the spoon further back from it.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: voice RAJ
- id: clar-feed-01
  trajectory: feeding
  utterance: Eh, I'm not keen on that, love.
  expect: {outcome: clarify}
  note: voice MAG
- id: clar-feed-02
  trajectory: feeding
  utterance: Um... something about when it comes to my mouth, it's... I don't know.
  expect: {outcome: clarify}
  note: voice PRI
- id: ign-feed-01
  trajectory: feeding
  utterance: That's it, Mum, nice big mouthful.
  expect: {outcome: ignore}
  note: voice TOM
- id: ign-feed-02
  trajectory: feeding
  utterance: Mm, this soup's gorgeous, did the kitchen make it this morning?
  expect: {outcome: no_change}
  note: voice BEV
- id: imp-feed-01
  trajectory: feeding
  utterance: Can you give it a blow first, honey? It's scalding.
  expect: {outcome: no_change}
  note: voice BEV
