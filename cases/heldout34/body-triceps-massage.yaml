# cases/heldout34: held-back set, never tune on it (see README.md)
cases:
- id: vel-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: Ooh, could you take it a bit slower? I like to feel it working.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: You're rushing it, love. Slow right down.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: That's a bit pedestrian, you can pick up the pace.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-tri-04
  trajectory: scenes/triceps-massage.yaml
  utterance: Go a good deal quicker over the elbow end, the top's fine as it is.
  expect:
    outcome: change
    velocity:
      at: {near: right elbow}
      factor: up
      unchanged: {near: right shoulder}
- id: vel-tri-05
  trajectory: scenes/triceps-massage.yaml
  utterance: Could you speed the whole thing up by about a third?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.4]
- id: frc-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: Bit more pressure, I can hardly feel it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: Ow, that's too hard just above the elbow.
  expect:
    outcome: change
    force:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: frc-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: Press in a lot firmer near the top, by the shoulder, that's where the knot is.
  expect:
    outcome: change
    force:
      at: {near: right shoulder}
      factor: up
      unchanged: {near: right elbow}
- id: frc-tri-04
  trajectory: scenes/triceps-massage.yaml
  utterance: Could you halve how hard you're pressing on it?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: frc-tri-05
  trajectory: scenes/triceps-massage.yaml
  utterance: Ease off on the pressure just a tiny bit.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: pos-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: Can you work a bit closer in to the shoulder?
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      toward: right shoulder
- id: pos-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: Don't go so near my elbow, the bone's tender there.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: pos-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: Start a bit further up my arm, not right on the point of the elbow.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      toward: right shoulder
- id: pos-tri-04
  trajectory: scenes/triceps-massage.yaml
  utterance: Could you shift over to your left a touch? Sorry, my left.
  expect:
    outcome: change
    position:
      at: &id001 [3, 4, 5, 8, 9, 10, 13, 14, 15]
      direction: left
- id: pos-tri-05
  trajectory: scenes/triceps-massage.yaml
  utterance: A little lower down, you're practically in my armpit.
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      direction: down
- id: pos-tri-06
  trajectory: scenes/triceps-massage.yaml
  utterance: Over to the right a little, you're drifting onto my back.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: stage-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: You can come in quicker when you're reaching for me, it's only the rubbing that needs to
    be slow.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: *id001
- id: stage-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: Slower when you pull away at the end, you made me jump last time.
  expect:
    outcome: change
    velocity:
      at: [17, 18]
      factor: down
      unchanged: *id001
- id: stage-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: When you're coming towards me, ease up on the speed a bit, I don't like things flying at
    me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: multi-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: Slower and a bit firmer, that's how the physio does it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [1.05, 1.6]
- id: multi-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: Lighter on the elbow, and you can move a little quicker overall.
  expect:
    outcome: change
    force:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: multi-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: Softer, and shift across to the right slightly.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: *id001
      direction: right
- id: hist-tri-01
  trajectory: scenes/triceps-massage.yaml
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Go on then, a touch more again.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 2.0]
- id: hist-tri-02
  trajectory: scenes/triceps-massage.yaml
  history:
  - {utterance: Slow down near my elbow., reply: "right elbow:\n    velocity: 1/2.0\nI'm slowing down\
      \ near your elbow."}
  utterance: No, I meant up by my shoulder.
  expect:
    outcome: change
    velocity:
      at: {near: right shoulder}
      factor: down
- id: hist-tri-03
  trajectory: scenes/triceps-massage.yaml
  history:
  - {utterance: Move a little to the left., reply: "global:\n    shift:\n        left: 0.03\nI'm moving\
      \ a little to your left."}
  utterance: Whoops, I meant the opposite direction, sorry.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: hist-tri-04
  trajectory: scenes/triceps-massage.yaml
  history:
  - {utterance: 'Hmm, that''s not quite right.', reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change?"}
  utterance: It's just going too quick for me.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-tri-05
  trajectory: scenes/triceps-massage.yaml
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Nah, put it back the way you had it before.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: asr-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: go slow or on my elbow
  expect:
    outcome: change
    velocity:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: asr-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: can you press hard her on the arm
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: a bit closer to my show there please
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      toward: right shoulder
- id: asr-tri-04
  trajectory: scenes/triceps-massage.yaml
  utterance: can you be a bit more jen tell
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: asr-tri-05
  trajectory: scenes/triceps-massage.yaml
  utterance: little bit lower down the arm please its two high
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      direction: down
- id: stop-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: Stop, stop, that's pinching!
  expect: {outcome: stop}
- id: stop-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: Right, I think that'll do, can you stop now please.
  expect: {outcome: stop}
- id: stop-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: Oh hang on, stop a sec, my phone's ringing.
  expect: {outcome: stop}
- id: stop-tri-04
  trajectory: scenes/triceps-massage.yaml
  utterance: Don't stop, that's lovely, just keep going like that.
  expect: {outcome: ignore}
- id: clar-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: Mm, I'm in two minds about that.
  expect: {outcome: clarify}
- id: clar-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: Something's off round the elbow.
  expect: {outcome: clarify}
- id: clar-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: That doesn't feel how it normally does.
  expect: {outcome: clarify}
- id: ign-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: My granddaughter's coming round later with the baby.
  expect: {outcome: ignore}
- id: ign-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: What's the weather doing outside, any sign of sun yet?
  expect: {outcome: no_change}
- id: ign-tri-03
  trajectory: scenes/triceps-massage.yaml
  utterance: I used to bowl for the village cricket team, that's how I did this shoulder in.
  expect: {outcome: no_change}
- id: imp-tri-01
  trajectory: scenes/triceps-massage.yaml
  utterance: Can you do my left knee as well after this?
  expect: {outcome: no_change}
- id: imp-tri-02
  trajectory: scenes/triceps-massage.yaml
  utterance: Could you warm the cream up a bit first? It's freezing.
  expect: {outcome: no_change}
