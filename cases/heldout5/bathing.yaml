# cases/heldout5: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Could you speed it up a touch? I'm getting cold sitting here.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-bath-02
  trajectory: bathing
  utterance: You're dragging that cloth along like a snail, love.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-bath-03
  trajectory: bathing
  utterance: Slow down near my elbow, it's a bit tender there.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: vel-bath-04
  trajectory: bathing
  utterance: Take it about half as fast, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: vel-bath-05
  trajectory: bathing
  utterance: Much quicker over the wrist part, please.
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: [1.8, 3.0]
      unchanged: {near: left elbow}
- id: frc-bath-01
  trajectory: bathing
  utterance: Press a little firmer, I can hardly feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-bath-02
  trajectory: bathing
  utterance: Ouch, that's way too hard on my wrist.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [0.33, 0.56]
      unchanged: {near: left elbow}
- id: frc-bath-03
  trajectory: bathing
  utterance: You can scrub harder than that, I won't break.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-bath-04
  trajectory: bathing
  utterance: Ease off the pressure by about a third.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: frc-bath-05
  trajectory: bathing
  utterance: A bit more pressure up by the elbow, please.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [1.05, 1.6]
      unchanged: {near: left wrist}
- id: pos-bath-01
  trajectory: bathing
  utterance: Could you reach a bit higher up my arm?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-bath-02
  trajectory: bathing
  utterance: Don't come so close to my wrist, it's sore.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-bath-03
  trajectory: bathing
  utterance: Stay nearer the elbow end, that's where it's grubby.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: pos-bath-04
  trajectory: bathing
  utterance: Keep a bit away from the elbow, I've got a bruise there.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
- id: stage-bath-01
  trajectory: bathing
  utterance: Come away a bit slower at the end, you startled me last time.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: [0.6, 0.95]
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-02
  trajectory: bathing
  utterance: Could you come in towards me a lot slower at the beginning?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [0.33, 0.56]
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-03
  trajectory: bathing
  utterance: Faster on the way back, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: multi-bath-01
  trajectory: bathing
  utterance: Slower and gentler, please, my skin's quite thin.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-bath-02
  trajectory: bathing
  utterance: Go a bit faster, but lighter around my wrist.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: multi-bath-03
  trajectory: bathing
  utterance: Push harder on the elbow and don't hang about on the way out.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: hist-bath-01
  trajectory: bathing
  history:
  - {utterance: Go slower., reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."}
  utterance: Mm, slower than that again, if you don't mind.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-bath-02
  trajectory: bathing
  history:
  - {utterance: Press harder on my wrist., reply: "left wrist:\n    force: 2.0\nI'm pressing harder at your wrist."}
  utterance: Oops, no, I meant my elbow.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
- id: hist-bath-03
  trajectory: bathing
  history:
  - {utterance: Speed up., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Actually, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: hist-bath-04
  trajectory: bathing
  history:
  - {utterance: That's not nice on my elbow., reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"}
  utterance: It's the pressure, just lighter.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: asr-bath-01
  trajectory: bathing
  utterance: go a bit slow her around my risk
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: [0.6, 0.95]
      unchanged: {near: left elbow}
- id: asr-bath-02
  trajectory: bathing
  utterance: press hard or on the elbow
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
- id: asr-bath-03
  trajectory: bathing
  utterance: could you be a bit gentle her
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, stop, that's enough!
  expect: {outcome: stop}
- id: stop-bath-02
  trajectory: bathing
  utterance: Hold on, please stop a moment.
  expect: {outcome: stop}
- id: stop-bath-03
  trajectory: bathing
  utterance: Okay stop now, I need the loo.
  expect: {outcome: stop}
- id: stop-bath-04
  trajectory: bathing
  utterance: Stop rubbing so hard, it stings.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, that isn't quite how I'd like it.
  expect: {outcome: clarify}
- id: clar-bath-02
  trajectory: bathing
  utterance: Something about that feels off on my elbow.
  expect: {outcome: clarify}
- id: clar-bath-03
  trajectory: bathing
  utterance: Ooh, I don't know about this.
  expect: {outcome: clarify}
- id: ign-bath-01
  trajectory: bathing
  utterance: My granddaughter's visiting this afternoon.
  expect: {outcome: ignore}
- id: ign-bath-02
  trajectory: bathing
  utterance: Is it Tuesday today?
  expect: {outcome: no_change}
- id: imp-bath-01
  trajectory: bathing
  utterance: Could you put some more soap on the flannel?
  expect: {outcome: no_change}
- id: imp-bath-02
  trajectory: bathing
  utterance: Do my right knee as well while you're at it.
  expect: {outcome: no_change}
