# cases/heldout36: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Ee, you're going a bit sharpish there, love, slow it down.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: Increase speed fifty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
- id: vel-bath-muchslower-03
  trajectory: bathing
  utterance: Oh goodness, it's all a bit of a whirlwind, could you go a great deal slower for me? I like to take my time with things these days.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-bath-wrist-04
  trajectory: bathing
  utterance: Um, maybe, if it's okay, could you go a touch slower round my wrist?
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: [0.6, 0.95]
      unchanged: {near: left elbow}
- id: frc-bath-softer-01
  trajectory: bathing
  utterance: She's got very thin skin, could you ease off the pressure a lot?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-bath-elbow-02
  trajectory: bathing
  utterance: Tha can press a bit harder on me elbow, it's nowt but dry skin there.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [1.05, 1.6]
      unchanged: {near: left wrist}
- id: frc-bath-double-03
  trajectory: bathing
  utterance: Force up. Double it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: pos-bath-upchain-01
  trajectory: bathing
  utterance: You keep doing the bit by my wrist, but it's really further up my arm that needs a good wash, sweetheart.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-bath-awaywrist-02
  trajectory: bathing
  utterance: I'd rather you, um, didn't get quite so close to my wrist, if that's alright, it's a bit tender.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-bath-downchain-03
  trajectory: bathing
  utterance: He'd like you to come down his arm a bit, more toward the wrist, when you're up at the elbow.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left wrist
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: When you're first coming over to me, could you come in slower? It makes me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-leave-02
  trajectory: bathing
  utterance: Once you're done and pulling away at the end, speed it up, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: *id001
- id: multi-bath-slowsoft-01
  trajectory: bathing
  utterance: Slow down and don't scrub so hard, you're not cleaning a doorstep.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-bath-fastelbow-02
  trajectory: bathing
  utterance: You could go a bit quicker overall, I've got my programme at six, but go gentler on my elbow because I knocked it on the door frame last week.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: multi-bath-firmwrist-03
  trajectory: bathing
  utterance: Press a bit more firmly, and slow down near his wrist, he's got a scar there from the drip.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
    velocity:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: Go a little slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Aye, bit more than that.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: Press harder on my elbow.
    reply: "left elbow:\n    force: 2.0\nI'm pressing harder at your elbow."
  utterance: Revert that last change you made.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [0.4, 0.7]
      unchanged: {near: left wrist}
- id: hist-bath-meantelbow-03
  trajectory: bathing
  history:
  - utterance: Be gentler on her wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
  utterance: No, no, sorry, I meant her elbow, not the wrist.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
- id: asr-bath-wrist-01
  trajectory: bathing
  utterance: can you be more jen tell on my risk
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: asr-bath-slower-02
  trajectory: bathing
  utterance: a little slow her please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: asr-bath-elbow-03
  trajectory: bathing
  utterance: press hard or on the el bow
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
- id: stop-bath-01
  trajectory: bathing
  utterance: Oh stop, stop, that's stinging me.
  expect: {outcome: stop}
- id: stop-bath-02
  trajectory: bathing
  utterance: Can you please stop now, she's had enough.
  expect: {outcome: stop}
- id: stop-bath-notstop-03
  trajectory: bathing
  utterance: Don't stop, love, you're doing grand.
  expect: {outcome: no_change}
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, no, that's not how I like it done, that.
  expect: {outcome: clarify}
- id: clar-bath-02
  trajectory: bathing
  utterance: Something's a bit funny round my elbow.
  expect: {outcome: clarify}
- id: ign-bath-01
  trajectory: bathing
  utterance: Our Sheila's coming round after tea.
  expect: {outcome: ignore}
- id: ign-bath-02
  trajectory: bathing
  utterance: Is it raining out, do you know?
  expect: {outcome: no_change}
- id: imp-bath-01
  trajectory: bathing
  utterance: The flannel's gone cold, could you warm it up for me?
  expect: {outcome: no_change}
