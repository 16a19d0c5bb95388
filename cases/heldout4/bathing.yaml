# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Could you speed it up a touch? We'll be here all day at this rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-bath-02
  trajectory: bathing
  utterance: Goodness, that's far too quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.6]
- id: vel-bath-03
  trajectory: bathing
  utterance: Take it nice and slow around my elbow, it's a bit tender.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: vel-bath-04
  trajectory: bathing
  utterance: You can go about twice as fast, honestly.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-bath-05
  trajectory: bathing
  utterance: Slow down just a smidge when you're at my wrist.
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: [0.6, 0.95]
      unchanged: {near: left elbow}
- id: frc-bath-01
  trajectory: bathing
  utterance: You can scrub a bit harder, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-bath-02
  trajectory: bathing
  utterance: Ooh, that's too rough.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-bath-03
  trajectory: bathing
  utterance: Ease off the pressure on my elbow, it's got arthritis.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: frc-bath-04
  trajectory: bathing
  utterance: Could you press about half as hard?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: frc-bath-05
  trajectory: bathing
  utterance: Really put some elbow grease into it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: pos-bath-01
  trajectory: bathing
  utterance: Can you get a bit closer to the elbow? You keep missing it.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: pos-bath-02
  trajectory: bathing
  utterance: Keep clear of my wrist, I've got a cut there.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-bath-03
  trajectory: bathing
  utterance: You're not quite reaching my wrist properly.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: pos-bath-04
  trajectory: bathing
  utterance: Don't go so near my elbow, please.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
- id: stage-bath-01
  trajectory: bathing
  utterance: When you're coming in at the start, slow down a bit, it makes me jumpy.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [0.6, 0.95]
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-02
  trajectory: bathing
  utterance: You can hurry up on the way back out once you're finished.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-03
  trajectory: bathing
  utterance: Slower as you pull away from my arm at the end.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: down
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: multi-bath-01
  trajectory: bathing
  utterance: Slower and a little gentler overall, please.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-bath-02
  trajectory: bathing
  utterance: Go faster, but lighter when you get to my wrist.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: multi-bath-03
  trajectory: bathing
  utterance: Press harder on my elbow and stay away from my wrist.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: hist-bath-01
  trajectory: bathing
  history:
  - utterance: Go slower.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
  utterance: Hmm, even slower than that.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-bath-02
  trajectory: bathing
  history:
  - utterance: Be gentler on my wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: No sorry, I meant my elbow.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
- id: hist-bath-03
  trajectory: bathing
  history:
  - utterance: Press a bit harder.
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: Actually forget that, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: hist-bath-04
  trajectory: bathing
  history:
  - utterance: This feels off.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're dragging it along too slowly.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-bath-01
  trajectory: bathing
  utterance: bit more jen tell on my risk please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: asr-bath-02
  trajectory: bathing
  utterance: could you go a tad fast or please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-bath-03
  trajectory: bathing
  utterance: two much pressure on the elbow
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, stop, that's my sore bit!
  expect: {outcome: stop}
- id: stop-bath-02
  trajectory: bathing
  utterance: Can you stop for a moment please?
  expect: {outcome: stop}
- id: stop-bath-03
  trajectory: bathing
  utterance: Stop rubbing so hard, it's stinging.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: stop-bath-04
  trajectory: bathing
  utterance: I'll tell you if I want you to stop.
  expect: {outcome: no_change}
- id: clar-bath-01
  trajectory: bathing
  utterance: Mm, I'm not sure about that.
  expect: {outcome: clarify}
- id: clar-bath-02
  trajectory: bathing
  utterance: That's not quite right on my elbow.
  expect: {outcome: clarify}
- id: clar-bath-03
  trajectory: bathing
  utterance: Could you do it differently?
  expect: {outcome: clarify}
- id: ign-bath-01
  trajectory: bathing
  utterance: The nurse said she'd be back at three.
  expect: {outcome: ignore}
- id: ign-bath-02
  trajectory: bathing
  utterance: This flannel's a lovely colour.
  expect: {outcome: ignore}
- id: imp-bath-01
  trajectory: bathing
  utterance: Can you put a bit more soap on the cloth?
  expect: {outcome: no_change}
- id: imp-bath-02
  trajectory: bathing
  utterance: Wash behind my ears while you're at it.
  expect: {outcome: no_change}
