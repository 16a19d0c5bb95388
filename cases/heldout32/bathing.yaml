# cases/heldout32: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-clappers-01
  trajectory: bathing
  utterance: Ooh, steady on, love, you're going like the clappers.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-bath-pct-02
  trajectory: bathing
  utterance: Reduce speed by thirty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.66, 0.74]
- id: vel-bath-pace-03
  trajectory: bathing
  utterance: Honestly, buddy, you could pick up the pace quite a bit, I've got a whole day ahead of me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.5, 3.0]
- id: vel-bath-elbow-04
  trajectory: bathing
  utterance: Um, could you maybe go a little slower when you get up near the elbow? If that's okay.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: [0.55, 0.96]
      unchanged: {near: left wrist}
- id: frc-bath-scrub-01
  trajectory: bathing
  utterance: You can give it a proper scrub, I'm not made of glass.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-bath-wrist-02
  trajectory: bathing
  utterance: Her wrist is ever so tender at the moment, can you go lighter just there?
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: frc-bath-bump-03
  trajectory: bathing
  utterance: Bump the force up slightly.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: pos-bath-cannula-01
  trajectory: bathing
  utterance: He's got a cannula in by his wrist, so keep the cloth away from there.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-bath-tophalf-02
  trajectory: bathing
  utterance: You're missing the top half of my forearm, go on further up my arm a bit.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-bath-shoulder-03
  trajectory: bathing
  utterance: I think... maybe you could reach a little higher, up past the elbow, towards my shoulder? Only if it's
    no trouble.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
- id: pos-bath-lower-04
  trajectory: bathing
  utterance: Don't go so far up, love, keep lower down, nearer me wrist.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left wrist
- id: stage-bath-dawdle-01
  trajectory: bathing
  utterance: When you're all finished and heading back out, you can go a lot quicker, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: [1.8, 3.0]
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-startled-02
  trajectory: bathing
  utterance: Could you come in slower at the start? She gets startled when it comes at her.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: multi-bath-terse-01
  trajectory: bathing
  utterance: Speed down, force up.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: up}
- id: multi-bath-heavy-02
  trajectory: bathing
  utterance: Go a bit quicker, love, but not so heavy on me elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: hist-bath-bitmore-01
  trajectory: bathing
  history:
  - {utterance: 'Slow down a bit, love.', reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: Bit more, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: hist-bath-meant-02
  trajectory: bathing
  history:
  - {utterance: Press harder on my wrist., reply: "left wrist:\n    force: 2.0\nI'll press harder at your wrist."}
  utterance: No, no, I meant my elbow, not the wrist.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
- id: hist-bath-rough-03
  trajectory: bathing
  history:
  - {utterance: Something's off at his elbow., reply: "global:\n    clarification: true\nWhat would you like me\
      \ to change about his elbow?"}
  utterance: It's too rough there, he says.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: asr-bath-slowor-01
  trajectory: bathing
  utterance: could you go a little slow or for me
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: asr-bath-risk-02
  trajectory: bathing
  utterance: less pressure on the risk please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: asr-bath-jentell-03
  trajectory: bathing
  utterance: be more jen tell around my elbow
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: stop-bath-plenty-01
  trajectory: bathing
  utterance: Stop, stop, stop, I've had enough of a wash for one day.
  expect: {outcome: stop}
- id: stop-bath-abort-02
  trajectory: bathing
  utterance: Abort. Stop now.
  expect: {outcome: stop}
- id: stop-bath-scrubbing-03
  trajectory: bathing
  utterance: Can you stop scrubbing so hard on her elbow?
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: clar-bath-unsure-01
  trajectory: bathing
  utterance: Hmm, I'm not sure I like that, actually.
  expect: {outcome: clarify}
- id: clar-bath-summat-02
  trajectory: bathing
  utterance: Summat's not right with me elbow.
  expect: {outcome: clarify}
- id: ign-bath-yankees-01
  trajectory: bathing
  utterance: Did you catch the Yankees game last night? What a mess.
  expect: {outcome: ignore}
- id: ign-bath-recording-02
  trajectory: bathing
  utterance: Sam, can you start the recording on the laptop?
  expect: {outcome: ignore}
- id: imp-bath-feet-01
  trajectory: bathing
  utterance: When you've done that, could you do me feet? They're ever so dry.
  expect: {outcome: no_change}
