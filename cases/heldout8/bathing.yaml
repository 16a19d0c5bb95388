# cases/heldout8: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Could you go a wee bit quicker? We'll be here all day at this rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: vel-bath-02
  trajectory: bathing
  utterance: Goodness, that's far too fast for me, slow it right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.6]
- id: vel-bath-03
  trajectory: bathing
  utterance: I think you could take your time a bit more, there's no rush.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-bath-04
  trajectory: bathing
  utterance: Can you move twice as fast as you are now?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-bath-05
  trajectory: bathing
  utterance: Ease up on the speed round my elbow, it's a bit bony there.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: frc-bath-01
  trajectory: bathing
  utterance: You can scrub a bit harder than that, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: frc-bath-02
  trajectory: bathing
  utterance: Ooh, that's a lot of pressure, go much lighter please.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-bath-03
  trajectory: bathing
  utterance: My wrist is a bit tender today, so go easy on it with the flannel.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: frc-bath-04
  trajectory: bathing
  utterance: Give the elbow a proper firm rub, it gets quite dry there.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
- id: frc-bath-05
  trajectory: bathing
  utterance: Could you cut the pressure by half, please?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-bath-01
  trajectory: bathing
  utterance: You're hovering a bit too close to my elbow for comfort.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
- id: pos-bath-02
  trajectory: bathing
  utterance: Come in a bit closer to my wrist, you're missing a bit there.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: pos-bath-03
  trajectory: bathing
  utterance: Could you get right in to the crook of my elbow?
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: pos-bath-04
  trajectory: bathing
  utterance: Keep well clear of my wrist, I've got a plaster on it.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: stage-bath-01
  trajectory: bathing
  utterance: When you're finished, could you pull away a bit more slowly?
  expect:
    outcome: change
    velocity:
      at: [17, 18, 19]
      factor: down
      unchanged: {near: left wrist}
- id: stage-bath-02
  trajectory: bathing
  utterance: You can come towards me quicker at the start, it's just the washing bit I want slow.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: {near: left elbow}
- id: stage-bath-03
  trajectory: bathing
  utterance: Going back to the basin at the end you can speed up a little.
  expect:
    outcome: change
    velocity:
      at: [17, 18, 19]
      factor: [1.05, 1.8]
      unchanged: {near: left wrist}
- id: multi-bath-01
  trajectory: bathing
  utterance: Slower, and a touch more gentle while you're at it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-bath-02
  trajectory: bathing
  utterance: Hurry up a bit overall but be gentle on my elbow.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: multi-bath-03
  trajectory: bathing
  utterance: Press harder and come closer to my wrist, you're barely touching it.
  expect:
    outcome: change
    force: {at: all, factor: up}
    position:
      at: {near: left wrist}
      toward: left wrist
- id: hist-bath-01
  trajectory: bathing
  history:
  - utterance: Could you be a bit more gentle?
    reply: "global:\n    force: 1/1.5\nI'm pressing a little more gently."
  utterance: Hmm, a smidge more than that.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: hist-bath-02
  trajectory: bathing
  history:
  - utterance: Speed up please.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Ah no, I liked it better before, can you put it back?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: hist-bath-03
  trajectory: bathing
  history:
  - utterance: Softer on the wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: Sorry, I meant my elbow, not my wrist.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
- id: asr-bath-01
  trajectory: bathing
  utterance: can you go a bit jen tell er on my arm
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: asr-bath-02
  trajectory: bathing
  utterance: less pressure on my risk please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: asr-bath-03
  trajectory: bathing
  utterance: go slow were it's too quick
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, stop, that's stinging!
  expect: {outcome: stop}
- id: stop-bath-02
  trajectory: bathing
  utterance: Right, that'll do, please stop now.
  expect: {outcome: stop}
- id: stop-bath-03
  trajectory: bathing
  utterance: Can you stop scrubbing my wrist so hard?
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I'm not sure I like that at all.
  expect: {outcome: clarify}
- id: clar-bath-02
  trajectory: bathing
  utterance: My elbow doesn't feel quite right with that.
  expect: {outcome: clarify}
- id: ign-bath-01
  trajectory: bathing
  utterance: My grandson's coming round for tea later, I must remember the biscuits.
  expect: {outcome: ignore}
- id: ign-bath-02
  trajectory: bathing
  utterance: Is it Tuesday today or Wednesday, I always lose track.
  expect: {outcome: ignore}
- id: imp-bath-01
  trajectory: bathing
  utterance: Could you make the water a bit warmer next time?
  expect: {outcome: no_change}
