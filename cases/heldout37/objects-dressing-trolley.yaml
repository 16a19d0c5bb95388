# cases/heldout37: held-back set, never tune on it (see README.md)
cases:
- id: obj-trl-vel-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: Could you speed up a bit? We've got a clinic starting in ten minutes.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-trl-vel-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: Blimey, you're going at a snail's pace.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-trl-vel-03
  trajectory: scenes/dressing-trolley.yaml
  utterance: Slow it right down round the sharps bin, I don't want it knocked over.
  expect:
    outcome: change
    velocity:
      at: {near: sharps bin}
      factor: down
      unchanged: {near: blood pressure cuff}
- id: obj-trl-vel-04
  trajectory: scenes/dressing-trolley.yaml
  utterance: Take it about thirty percent slower overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.66, 0.74]
- id: obj-trl-frc-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: There's still dried gunk on there, you'll need to put some elbow grease into it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-trl-frc-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: Ease off the pressure a touch near the hand gel, the pump's wobbling.
  expect:
    outcome: change
    force:
      at: {near: hand gel}
      factor: down
      unchanged: {near: sharps bin}
- id: obj-trl-frc-03
  trajectory: scenes/dressing-trolley.yaml
  utterance: Press twice as hard, it's not shifting anything.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: obj-trl-pos-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: Get in closer to the kidney dish, you're missing a ring right by it.
  expect:
    outcome: change
    position:
      at: {near: kidney dish}
      toward: kidney dish
- id: obj-trl-pos-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: Keep your distance from the sharps bin, please.
  expect:
    outcome: change
    position:
      at: {near: sharps bin}
      away_from: sharps bin
- id: obj-trl-pos-03
  trajectory: scenes/dressing-trolley.yaml
  utterance: Shift the whole thing a little to the left, you keep missing that edge.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-trl-pos-04
  trajectory: scenes/dressing-trolley.yaml
  utterance: Come forward a few centimetres, the back edge isn't getting done.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-trl-pos-05
  trajectory: scenes/dressing-trolley.yaml
  utterance: Don't crowd the blood pressure cuff, the tubing's hanging down there.
  expect:
    outcome: change
    position:
      at: {near: blood pressure cuff}
      away_from: blood pressure cuff
- id: obj-trl-pos-06
  trajectory: scenes/dressing-trolley.yaml
  utterance: Pull back a little, you're going over the far edge.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-trl-stage-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: When you're coming in to start, take it slower, you nearly clipped the trolley last time.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
- id: obj-trl-stage-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: Once you've finished wiping you can whip the arm away quicker.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
- id: obj-trl-multi-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: Slower and a bit gentler, please, this is a brand new trolley top.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-trl-multi-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: Go a bit quicker in general but be careful round the box of gloves, softer there.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: box of gloves}
      factor: down
      unchanged: {near: hand gel}
- id: obj-trl-multi-03
  trajectory: scenes/dressing-trolley.yaml
  utterance: Press harder, and stay away from the kidney dish while you're at it.
  expect:
    outcome: change
    force: {at: all, factor: up}
    position:
      at: {near: kidney dish}
      away_from: kidney dish
- id: obj-trl-hist-01
  trajectory: scenes/dressing-trolley.yaml
  history:
  - {utterance: Go slower., reply: "global:\n    velocity: 1/2.0\nI'm slowing down."}
  utterance: Slower again, if anything, that's still quick for a trolley.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-trl-hist-02
  trajectory: scenes/dressing-trolley.yaml
  history:
  - {utterance: Softer around the hand gel., reply: "hand gel:\n    force: 1/2.0\nI'll be gentler around the hand gel."}
  utterance: Actually, on second thoughts, put the hand gel bit back the way you had it.
  expect:
    outcome: change
    force:
      at: {near: hand gel}
      factor: up
      unchanged: {near: sharps bin}
- id: obj-trl-hist-03
  trajectory: scenes/dressing-trolley.yaml
  history:
  - {utterance: 'Hmm, not near the dish like that.', reply: "global:\n    clarification: true\nWhat would you like me to change near the kidney dish?"}
  utterance: Just go gentler there.
  expect:
    outcome: change
    force:
      at: {near: kidney dish}
      factor: down
      unchanged: {near: sharps bin}
- id: obj-trl-hist-04
  trajectory: scenes/dressing-trolley.yaml
  history:
  - {utterance: Shift a bit to the left., reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."}
  utterance: Oops, wrong way, I meant the other side.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-trl-asr-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: slow down near the sharp spin
  expect:
    outcome: change
    velocity:
      at: {near: sharps bin}
      factor: down
      unchanged: {near: blood pressure cuff}
- id: obj-trl-asr-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: go jen tler on the kidding dish
  expect:
    outcome: change
    force:
      at: {near: kidney dish}
      factor: down
      unchanged: {near: sharps bin}
- id: obj-trl-asr-03
  trajectory: scenes/dressing-trolley.yaml
  utterance: can you go fast or please nurse is waiting
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-trl-asr-04
  trajectory: scenes/dressing-trolley.yaml
  utterance: keep a way from the hand jell
  expect:
    outcome: change
    position:
      at: {near: hand gel}
      away_from: hand gel
- id: obj-trl-stop-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: Stop! There's a needle cap on there.
  expect: {outcome: stop}
- id: obj-trl-stop-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: Okay, please stop now, the nurse needs the trolley.
  expect: {outcome: stop}
- id: obj-trl-stop-03
  trajectory: scenes/dressing-trolley.yaml
  utterance: Stop scrubbing so hard at the dressing packs, you'll tear the wrappers.
  expect:
    outcome: change
    force:
      at: {near: dressing packs}
      factor: down
      unchanged: {near: sharps bin}
- id: obj-trl-clar-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: Hmm, I'm not sure that's quite how we do the trolleys.
  expect: {outcome: clarify}
- id: obj-trl-clar-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: No, no, not like that by the gloves.
  expect: {outcome: clarify}
- id: obj-trl-clar-03
  trajectory: scenes/dressing-trolley.yaml
  utterance: That looks a bit off to me.
  expect: {outcome: clarify}
- id: obj-trl-ign-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: Has anyone seen the ward sister this morning?
  expect: {outcome: ignore}
- id: obj-trl-ign-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: Right, I'm going to grab a coffee before the next patient.
  expect: {outcome: ignore}
- id: obj-trl-imp-01
  trajectory: scenes/dressing-trolley.yaml
  utterance: Be careful round the stethoscope.
  expect: {outcome: no_change}
- id: obj-trl-imp-02
  trajectory: scenes/dressing-trolley.yaml
  utterance: Give the thermometer a proper wipe while you're at it.
  expect: {outcome: no_change}
