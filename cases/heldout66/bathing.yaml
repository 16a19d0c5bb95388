# cases/heldout66: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-fair-lick
  trajectory: bathing
  note: 'voice: Maggie'
  utterance: Ooh, you're going at a fair old lick, love. Slow down a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-bath-plus-fifty
  trajectory: bathing
  note: 'voice: Dev'
  utterance: Bump the wipe speed fifty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.45
      - 1.55
- id: vel-bath-cows-home
  trajectory: bathing
  note: 'voice: Harold'
  utterance: Honey, at this rate we'll be here till the cows come home. You can pick up the pace a whole lot.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id001
      - 1.8
      - 3.0
- id: vel-bath-carer-elbow
  trajectory: bathing
  note: 'voice: Rosa'
  utterance: He tenses up every time you get to his elbow. Could you slow down around there?
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: frc-bath-not-glass
  trajectory: bathing
  note: 'voice: Harold'
  utterance: You can scrub a good deal harder than that, I'm not made of glass.
  expect:
    outcome: change
    force:
      at: all
      factor: *id001
- id: frc-bath-hedge-wrist
  trajectory: bathing
  note: 'voice: Priya'
  utterance: Um, sorry, could you maybe ease off just a little on my wrist? The skin's kind of thin there.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: &id002
      - 0.6
      - 0.97
      unchanged:
        near: left elbow
- id: frc-bath-halve
  trajectory: bathing
  note: 'voice: Dev'
  utterance: Cut contact force to fifty percent of nominal.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.47
      - 0.53
- id: pos-bath-away-wrist
  trajectory: bathing
  note: 'voice: Maggie'
  utterance: Can you keep a bit further away from my wrist, love? It's ever so tender.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-bath-past-elbow
  trajectory: bathing
  note: 'voice: Harold'
  utterance: While you're at it, keep on going up past my elbow, the top of my arm could use a wash too.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left shoulder
- id: pos-bath-lower-down
  trajectory: bathing
  note: 'voice: Priya'
  utterance: Hmm, you don't have to go quite so far up. Maybe stay a bit lower down my arm?
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      away_from: left elbow
- id: stage-bath-way-in
  trajectory: bathing
  note: 'voice: Maggie'
  utterance: Don't come rushing over at the start, love, it makes me jump. Nice and slow on the way in.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
        near: left wrist
- id: stage-bath-exit
  trajectory: bathing
  note: 'voice: Dev'
  utterance: After the last stroke, faster on the exit.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged:
        near: left wrist
- id: multi-bath-carer-both
  trajectory: bathing
  note: 'voice: Rosa'
  utterance: She finds it all a bit much. Can you slow down and not press so hard?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-bath-arthritis
  trajectory: bathing
  note: 'voice: Harold'
  utterance: Go on and speed it up a little, but take it easy on that elbow of mine, the arthritis is acting up.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: hist-bath-bit-more
  trajectory: bathing
  note: 'voice: Maggie'
  history:
  - utterance: Could you go a touch slower, love?
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Aye, bit more o' that, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-bath-revert
  trajectory: bathing
  note: 'voice: Dev'
  history:
  - utterance: Increase force at the elbow.
    reply: "left elbow:\n    force: 2.0\nI'm pressing harder at your elbow."
  utterance: Negative. Roll back the previous adjustment.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: hist-bath-answer
  trajectory: bathing
  note: 'voice: Priya'
  history:
  - utterance: Hmm, I don't know, something's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: I think... it's just going a little too quick for me, maybe?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-bath-meant-elbow
  trajectory: bathing
  note: 'voice: Rosa'
  history:
  - utterance: Be gentler on her wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
  utterance: Sorry, not her wrist, I meant her elbow.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
- id: asr-bath-gentle-wrist
  trajectory: bathing
  note: 'voice: Tomas'
  utterance: be a little jen tiller on my risk please
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: *id002
      unchanged:
        near: left elbow
- id: asr-bath-slower
  trajectory: bathing
  note: 'voice: Tomas'
  utterance: slow were please your to fast
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bath-rub-elbow
  trajectory: bathing
  note: 'voice: Tomas'
  utterance: your rubbing to hard on my elbow
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: stop-bath-hurting
  trajectory: bathing
  note: 'voice: Maggie'
  utterance: Stop, stop! Ooh, that's hurting.
  expect:
    outcome: stop
- id: stop-bath-enough
  trajectory: bathing
  note: 'voice: Priya'
  utterance: Okay, um, can you please stop now? I think that's enough.
  expect:
    outcome: stop
- id: stop-bath-not-red-skin
  trajectory: bathing
  note: 'voice: Harold'
  utterance: Could you stop rubbing so darn hard? My skin's going red as a beet.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: clar-bath-carer-elbow
  trajectory: bathing
  note: 'voice: Rosa'
  utterance: He doesn't like that, around his elbow.
  expect:
    outcome: clarify
- id: clar-bath-nurse
  trajectory: bathing
  note: 'voice: Maggie'
  utterance: Ee, no, that's not how the nurse does it.
  expect:
    outcome: clarify
- id: ign-bath-denver
  trajectory: bathing
  note: 'voice: Harold'
  utterance: My granddaughter's flying in from Denver on Sunday, first time in two years.
  expect:
    outcome: ignore
- id: ign-bath-rain
  trajectory: bathing
  note: 'voice: Priya'
  utterance: Is it supposed to rain later, do you know?
  expect:
    outcome: no_change
- id: imp-bath-soap
  trajectory: bathing
  note: 'voice: Maggie'
  utterance: Put a bit more soap on that flannel, would you, love?
  expect:
    outcome: no_change
