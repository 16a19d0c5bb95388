# cases/heldout66: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-molasses
  trajectory: feeding
  note: 'voice: Harold'
  utterance: Lord, this is slower than molasses in January, I'll starve before the next bite.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-feed-scale
  trajectory: feeding
  note: 'voice: Dev'
  utterance: Scale velocity by 1.5.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.45
      - 1.55
- id: vel-feed-carer-mum
  trajectory: feeding
  note: 'voice: Rosa'
  utterance: Mum can't keep up, can you go slower for her?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-feed-at-mouth
  trajectory: feeding
  note: 'voice: Priya'
  utterance: Could you, um, slow down a little when you're right at my mouth?
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor:
      - 0.6
      - 0.97
      unchanged:
        near: bowl
- id: frc-feed-lips
  trajectory: feeding
  note: 'voice: Maggie'
  utterance: You're pushing that spoon on my lips, love, softer.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-bowl-firmer
  trajectory: feeding
  note: 'voice: Harold'
  utterance: Dig into that bowl a bit firmer, you keep coming up empty.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor:
      - 1.03
      - 1.6
      unchanged:
        near: mouth
- id: frc-feed-across-board
  trajectory: feeding
  note: 'voice: Dev'
  utterance: Lower the force across the board.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-feed-lean
  trajectory: feeding
  note: 'voice: Priya'
  utterance: Sorry, could you bring it a little closer? I have to lean forward quite a lot to reach the spoon.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-eye-out
  trajectory: feeding
  note: 'voice: Maggie'
  utterance: Not so close to my face, love, you'll have my eye out.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-deeper
  trajectory: feeding
  note: 'voice: Harold'
  utterance: Go a bit deeper into the bowl, you're only skimming the top.
  expect:
    outcome: change
    position:
      at:
        near: bowl
      toward: bowl
- id: stage-feed-carer-up
  trajectory: feeding
  note: 'voice: Rosa'
  utterance: Slower when you're bringing the spoon up to her, please, she gets nervous.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
      unchanged:
        near: bowl
- id: stage-feed-back-to-bowl
  trajectory: feeding
  note: 'voice: Dev'
  utterance: Increase velocity on the bowl-bound return segment.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      factor: up
      unchanged:
        near: mouth
- id: multi-feed-trip-lips
  trajectory: feeding
  note: 'voice: Priya'
  utterance: Um, could you go slower on the way up to my mouth, and maybe not press it against my lips so hard?
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
      unchanged:
        near: bowl
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: multi-feed-speed-reach
  trajectory: feeding
  note: 'voice: Harold'
  utterance: Speed it up some, and bring that spoon a tad closer, I can't quite reach.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        near: mouth
      toward: mouth
- id: hist-feed-wee-bit
  trajectory: feeding
  note: 'voice: Maggie'
  history:
  - utterance: Go a bit faster, love.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: And a wee bit more again.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-feed-cancel
  trajectory: feeding
  note: 'voice: Dev'
  history:
  - utterance: Slow down near the mouth.
    reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."
  utterance: Cancel that last change.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: up
      unchanged:
        near: bowl
- id: hist-feed-carer-answer
  trajectory: feeding
  note: 'voice: Rosa'
  history:
  - utterance: She's not happy with that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're coming in too close to her face.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: hist-feed-little-more
  trajectory: feeding
  note: 'voice: Priya'
  history:
  - utterance: Could you bring the spoon a bit closer to my mouth?
    reply: "mouth:\n    attract: 1.5\nI'm bringing the spoon a little closer to your mouth."
  utterance: Maybe just a little more?
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: asr-feed-mouse
  trajectory: feeding
  note: 'voice: Tomas'
  utterance: go slow or by my mouse
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: asr-feed-quick-or
  trajectory: feeding
  note: 'voice: Tomas'
  utterance: quick or please im starving
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-feed-way-to-slow
  trajectory: feeding
  note: 'voice: Tomas'
  utterance: your going way to slow
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: stop-feed-plenty
  trajectory: feeding
  note: 'voice: Maggie'
  utterance: Stop, love, I've had plenty.
  expect:
    outcome: stop
- id: stop-feed-coughing
  trajectory: feeding
  note: 'voice: Rosa'
  utterance: Please stop a sec, she's started coughing.
  expect:
    outcome: stop
- id: stop-feed-not-chewing
  trajectory: feeding
  note: 'voice: Harold'
  utterance: Stop rushing me, honey, I ain't done chewing yet.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
- id: clar-feed-awkward
  trajectory: feeding
  note: 'voice: Priya'
  utterance: Hmm, that's a bit awkward for me, I think?
  expect:
    outcome: clarify
- id: clar-feed-comes-at-me
  trajectory: feeding
  note: 'voice: Maggie'
  utterance: I don't like the way that spoon comes at me.
  expect:
    outcome: clarify
- id: ign-feed-soup
  trajectory: feeding
  note: 'voice: Maggie'
  utterance: Ooh, that's a lovely drop of soup, that.
  expect:
    outcome: ignore
- id: ign-feed-ballgame
  trajectory: feeding
  note: 'voice: Harold'
  utterance: Did y'all catch the ballgame last night?
  expect:
    outcome: no_change
- id: imp-feed-blow
  trajectory: feeding
  note: 'voice: Rosa'
  utterance: Can you blow on it first? It's too hot for her.
  expect:
    outcome: no_change
