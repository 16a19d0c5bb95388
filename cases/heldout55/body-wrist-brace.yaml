# cases/heldout55: held-back set, never tune on it (see README.md)
cases:
- id: vel-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: Bit faster, I've got a bus at ten past.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: Whoa, slow down, you're rushing it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: Go slower over my hand, it makes me flinch when you whizz past.
  expect:
    outcome: change
    velocity:
      at: {near: left hand}
      factor: down
      unchanged: {near: left forearm}
- id: vel-brace-04
  trajectory: scenes/wrist-brace.yaml
  utterance: Could you do it at half the speed?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: vel-brace-05
  trajectory: scenes/wrist-brace.yaml
  utterance: No need to creep along by my forearm, you can go quicker there.
  expect:
    outcome: change
    velocity:
      at: {near: left forearm}
      factor: up
      unchanged: {near: left hand}
- id: frc-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: Can you press the straps down a little firmer so they actually stay put?
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: Ow! That's way too hard on my wrist.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [0.3, 0.7]
- id: frc-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: You can lean on the forearm strap harder, it's not sticking.
  expect:
    outcome: change
    force:
      at: {near: left forearm}
      factor: up
      unchanged: {near: left hand}
- id: frc-brace-04
  trajectory: scenes/wrist-brace.yaml
  utterance: Lighter touch on my hand please, it's the arthritis.
  expect:
    outcome: change
    force:
      at: {near: left hand}
      factor: down
      unchanged: {near: left forearm}
- id: frc-brace-05
  trajectory: scenes/wrist-brace.yaml
  utterance: Ease off the pressure on the straps by about a third.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: pos-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: That top strap wants to sit a bit further up my arm.
  expect:
    outcome: change
    position:
      at: {near: left forearm}
      toward: left elbow
- id: pos-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: Bring the wrist strap down a little.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left hand
- id: pos-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: You're right on the bony bit of my wrist, keep off it a bit.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-brace-04
  trajectory: scenes/wrist-brace.yaml
  utterance: Uh, can you get in closer to my hand with the first one? It's flapping about.
  expect:
    outcome: change
    position:
      at: {near: left hand}
      toward: left hand
- id: pos-brace-05
  trajectory: scenes/wrist-brace.yaml
  utterance: Shift the middle strap a little further up my arm, would you.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left forearm
- id: pos-brace-06
  trajectory: scenes/wrist-brace.yaml
  utterance: Bring the palm strap up a touch, nearer my wrist.
  expect:
    outcome: change
    position:
      at: {near: left hand}
      toward: left wrist
- id: stage-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: Bring it in more slowly at the beginning, it gave me a fright.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 6, 7, 9, 10]
- id: stage-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: When you're done and heading off, speed up, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at: [12, 13]
      factor: up
      unchanged: *id001
- id: stage-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: Go slower when you pull away at the end, you jerked my arm last time.
  expect:
    outcome: change
    velocity:
      at: [12, 13]
      factor: down
      unchanged: *id001
- id: multi-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: Slower, and press harder on the straps.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: up}
- id: multi-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: Quicker overall, but lighter on the forearm strap.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left forearm}
      factor: down
      unchanged: {near: left hand}
- id: multi-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: A bit closer in to my hand, and not so much pressure there.
  expect:
    outcome: change
    position:
      at: {near: left hand}
      toward: left hand
    force:
      at: {near: left hand}
      factor: down
      unchanged: {near: left forearm}
- id: hist-brace-01
  trajectory: scenes/wrist-brace.yaml
  history:
  - {utterance: Press a bit harder., reply: "global:\n    force: 1.5\nI'm pressing a little harder."}
  utterance: Hmm, a touch more again.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: hist-brace-02
  trajectory: scenes/wrist-brace.yaml
  history:
  - {utterance: Go slower around my forearm., reply: "left forearm:\n    velocity: 1/2.0\nI'm slowing down at your forearm."}
  utterance: Sorry, no, I meant my hand.
  expect:
    outcome: change
    velocity:
      at: {near: left hand}
      factor: down
- id: hist-brace-03
  trajectory: scenes/wrist-brace.yaml
  history:
  - {utterance: 'Could you go a bit quicker?', reply: "global:\n    velocity: 1.5\nI'm going a little faster."}
  utterance: Oops, no, go back to how you were.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.75]
- id: hist-brace-04
  trajectory: scenes/wrist-brace.yaml
  history:
  - {utterance: That's not very comfy., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: The wrist strap, it's pressing in too much.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
- id: hist-brace-05
  trajectory: scenes/wrist-brace.yaml
  history:
  - {utterance: Move closer to my hand., reply: "left hand:\n    attract: 2.0\nI'm moving closer to your hand."}
  utterance: That's too far now, ease it back a bit.
  expect:
    outcome: change
    position:
      at: {near: left hand}
      away_from: left hand
- id: asr-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: could you go a bit slow were I can't see what you're doing
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: asr-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: press harder on the four arm strap
  expect:
    outcome: change
    force:
      at: {near: left forearm}
      factor: up
      unchanged: {near: left hand}
- id: asr-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: bit lighter on my rest please it's still swollen
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
- id: asr-brace-04
  trajectory: scenes/wrist-brace.yaml
  utterance: um close her to my elbow with the top one
  expect:
    outcome: change
    position:
      at: {near: left forearm}
      toward: left elbow
- id: asr-brace-05
  trajectory: scenes/wrist-brace.yaml
  utterance: could you go at twice the seed
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 2.2]
- id: stop-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: Stop! My sleeve's caught under it.
  expect: {outcome: stop}
- id: stop-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: Can you stop for a moment, please?
  expect: {outcome: stop}
- id: stop-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: Right, stop, that's pinching.
  expect: {outcome: stop}
- id: stop-brace-04
  trajectory: scenes/wrist-brace.yaml
  utterance: Stop pressing so hard on my knuckles.
  expect:
    outcome: change
    force:
      at: {near: left hand}
      factor: down
      unchanged: {near: left forearm}
- id: clar-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: Nah, that's not how the nurse does it.
  expect: {outcome: clarify}
- id: clar-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: My wrist feels odd.
  expect: {outcome: clarify}
- id: clar-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: That's a bit... I dunno.
  expect: {outcome: clarify}
- id: ign-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: The physio said I'd need this on for six weeks.
  expect: {outcome: ignore}
- id: ign-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: Has the post been yet, do you know?
  expect: {outcome: no_change}
- id: ign-brace-03
  trajectory: scenes/wrist-brace.yaml
  utterance: I busted it falling off a stepladder, if you can believe that.
  expect: {outcome: ignore}
- id: imp-brace-01
  trajectory: scenes/wrist-brace.yaml
  utterance: Could you do one on my other wrist too?
  expect: {outcome: no_change}
- id: imp-brace-02
  trajectory: scenes/wrist-brace.yaml
  utterance: Make the brace a size smaller.
  expect: {outcome: no_change}
