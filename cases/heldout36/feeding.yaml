# cases/heldout36: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-faster-01
  trajectory: feeding
  utterance: Come on, I'll be here all day at this rate, shift yourself.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-feed-muchslower-02
  trajectory: feeding
  utterance: Could you bring it much more slowly? He has trouble swallowing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-feed-pct-03
  trajectory: feeding
  utterance: Speed plus twenty percent, go.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: You're pushing the spoon into my lips, ease off a bit.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: [0.6, 0.95]
      unchanged: {near: bowl}
- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: You're only getting a tiny smear each time, dig into the bowl a bit harder, would you?
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: frc-feed-gentle-03
  trajectory: feeding
  utterance: Could everything be, um, a little gentler maybe?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: Bring it right up to me mouth, I can't reach that far.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-away-02
  trajectory: feeding
  utterance: Not so close to her face, she doesn't like it right at her mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: Spoon a bit higher at the mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
- id: pos-feed-bowl-04
  trajectory: feeding
  utterance: I think, maybe, you could get a bit closer to the bowl when you scoop? You're sort of missing it.
  expect:
    outcome: change
    position:
      at: {near: bowl}
      toward: bowl
- id: stage-feed-tomouth-01
  trajectory: feeding
  utterance: Slow down on the way up to my mouth, I get nervous.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-back-02
  trajectory: feeding
  utterance: Going back to the bowl you can be quicker.
  expect:
    outcome: change
    velocity:
      at: [8, 15, 22]
      factor: up
      unchanged: [7, 14, 21]
- id: multi-feed-01
  trajectory: feeding
  utterance: Slower, and don't press so hard on my lips.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: multi-feed-02
  trajectory: feeding
  utterance: Oh, you could speed up a little bit, dear, and come a touch nearer my mouth, my neck's not what it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    position:
      at: {near: mouth}
      toward: mouth
- id: multi-feed-03
  trajectory: feeding
  utterance: Half speed, less force.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
    force: {at: all, factor: down}
- id: hist-feed-more-01
  trajectory: feeding
  history:
  - utterance: Go slower on the way to my mouth.
    reply: "waypoint 6:\n    velocity: 1/2.0\nwaypoint 13:\n    velocity: 1/2.0\nwaypoint 20:\n    velocity: 1/2.0\nI'll go slower on the way to your mouth."
  utterance: Even slower, love.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - utterance: Push harder into the bowl.
    reply: "bowl:\n    force: 2.0\nI'll scoop more firmly."
  utterance: Sorry, can you put that back the way it was?
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: [0.4, 0.7]
      unchanged: {near: mouth}
- id: hist-feed-clarify-03
  trajectory: feeding
  history:
  - utterance: That's not very nice.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Um, I suppose it's, like, coming at me too quick?
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-feed-mouth-01
  trajectory: feeding
  utterance: not so close to my mouse with it
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: asr-feed-faster-02
  trajectory: feeding
  utterance: you can go a bit fast or
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-feed-gentle-03
  trajectory: feeding
  utterance: jen tiller with the spoon please
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop, stop! I need to cough.
  expect: {outcome: stop}
- id: stop-feed-02
  trajectory: feeding
  utterance: Please stop for a moment, I'm still chewing.
  expect: {outcome: stop}
- id: stop-feed-notstop-03
  trajectory: feeding
  utterance: Stop rushing me, I've not finished chewing.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: clar-feed-01
  trajectory: feeding
  utterance: Mm, that's awkward for me.
  expect: {outcome: clarify}
- id: clar-feed-02
  trajectory: feeding
  utterance: Something's not quite right with the way it comes up to my mouth.
  expect: {outcome: clarify}
- id: ign-feed-01
  trajectory: feeding
  utterance: Mmm, that's tasty.
  expect: {outcome: ignore}
- id: ign-feed-02
  trajectory: feeding
  utterance: Did you see the Yankees lost again last night?
  expect: {outcome: no_change}
- id: imp-feed-01
  trajectory: feeding
  utterance: Could you put a bit of sugar on it first?
  expect: {outcome: no_change}
