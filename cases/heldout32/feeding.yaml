# cases/heldout32: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-starving-01
  trajectory: feeding
  utterance: I'm starving here, could you speed things up?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-feed-allnight-02
  trajectory: feeding
  utterance: Just a touch quicker, love, I'll be here all night.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-feed-getready-03
  trajectory: feeding
  utterance: Can you slow down when you get close to his mouth? He needs time to get ready.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: vel-feed-pct-04
  trajectory: feeding
  utterance: Increase velocity twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: Um, the spoon is pressing a bit hard against my lips, maybe?
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: Press harder into the bowl when scooping.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: frc-feed-bruises-03
  trajectory: feeding
  utterance: Everything a bit lighter, please, she bruises easily.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.55, 0.95]
- id: pos-feed-mile-01
  trajectory: feeding
  utterance: You're stopping a mile off, bring it right up to me mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-backoff-02
  trajectory: feeding
  utterance: Whoa, you're getting kinda close to my face there, back off a little.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-chin-03
  trajectory: feeding
  utterance: Could the spoon maybe come in a little higher? It's sort of hitting my chin.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
- id: pos-feed-dip-04
  trajectory: feeding
  utterance: Dip closer to the middle of the bowl.
  expect:
    outcome: change
    position:
      at: {near: bowl}
      toward: bowl
- id: stage-feed-slopping-01
  trajectory: feeding
  utterance: On the way over to me mouth, slow down a bit, you're slopping it.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: [0.55, 0.95]
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-zip-02
  trajectory: feeding
  utterance: After I've got the bite, you can zip back to the bowl way faster.
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: [1.8, 3.0]
      unchanged: [7, 14, 21]
- id: multi-feed-terse-01
  trajectory: feeding
  utterance: Lower velocity at the mouth, lower force in the bowl.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: multi-feed-quick-02
  trajectory: feeding
  utterance: Bring it a bit nearer, love, and slow down, I'm not as quick as I was.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    position:
      at: {near: mouth}
      toward: mouth
- id: hist-feed-morethan-01
  trajectory: feeding
  history:
  - {utterance: Slow down near my mouth., reply: "mouth:\n    velocity: 1/2.0\nI'll slow down near your mouth."}
  utterance: Hmm, could be a smidge more than that.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - {utterance: Go much faster., reply: "global:\n    velocity: 3.0\nI'm going much faster."}
  utterance: Oh no, that's too much, undo it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.3, 0.4]
- id: hist-feed-quick-03
  trajectory: feeding
  history:
  - {utterance: I don't like how it's coming at me., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change?"}
  utterance: It's coming in too quick.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: can you come a bit nearer to my mouse with it
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: asr-feed-mouse-02
  trajectory: feeding
  utterance: go slow when the spoons by my mouse
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: asr-feed-wayto-03
  trajectory: feeding
  utterance: your going way to fast
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: stop-feed-bursting-01
  trajectory: feeding
  utterance: That's enough now, stop, I'm full to bursting.
  expect: {outcome: stop}
- id: stop-feed-coughing-02
  trajectory: feeding
  utterance: Stop, please, he's coughing.
  expect: {outcome: stop}
- id: stop-feed-race-03
  trajectory: feeding
  utterance: Stop rushing me, man, it's not a race.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: clar-feed-working-01
  trajectory: feeding
  utterance: Eh, this isn't really working for me.
  expect: {outcome: clarify}
- id: clar-feed-funny-02
  trajectory: feeding
  utterance: Something about the spoon feels a bit funny?
  expect: {outcome: clarify}
- id: ign-feed-mam-01
  trajectory: feeding
  utterance: This apple sauce is just like me mam used to make.
  expect: {outcome: ignore}
- id: ign-feed-dad-02
  trajectory: feeding
  utterance: Is that nice, Dad? Do you want a drink after?
  expect: {outcome: ignore}
- id: imp-feed-napkin-01
  trajectory: feeding
  utterance: Could you grab me a napkin off the counter?
  expect: {outcome: no_change}
