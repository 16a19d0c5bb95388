# cases/heldout18: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-tad-quicker-01
  trajectory: bathing
  utterance: Would you mind going a tad quicker? We haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: vel-bath-far-too-fast-02
  trajectory: bathing
  utterance: Whoa, that's far too fast for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-bath-carer-elbow-03
  trajectory: bathing
  utterance: You can speed up round her elbow, she doesn't mind it there.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
- id: frc-bath-firmer-01
  trajectory: bathing
  utterance: Press a bit firmer, would you? I can hardly feel the flannel.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: frc-bath-elbow-grease-02
  trajectory: bathing
  utterance: You can scrub harder than that, put some elbow grease into it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-bath-thin-skin-03
  trajectory: bathing
  utterance: That's a bit rough on my skin, it's ever so thin these days.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-bath-carer-wrist-04
  trajectory: bathing
  utterance: She's wincing, go easy on her wrist.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: pos-bath-reach-elbow-01
  trajectory: bathing
  utterance: You're not quite getting to the elbow, could you get closer there?
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: pos-bath-keep-off-wrist-02
  trajectory: bathing
  utterance: Keep off my wrist if you can, it's still tender from the blood test.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: Come in a little slower each time, before you touch my arm.
  expect:
    outcome: change
    velocity:
      at: [2, 6, 10, 14]
      factor: [0.6, 0.95]
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-leave-quicker-02
  trajectory: bathing
  utterance: When you've finished washing and you're going back, you can go a good bit quicker.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: *id001
- id: multi-bath-slower-firmer-01
  trajectory: bathing
  utterance: Slow down a touch and press a little harder.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force:
      at: all
      factor: [1.05, 1.6]
- id: multi-bath-wrist-elbow-02
  trajectory: bathing
  utterance: Be softer at my wrist, but you can go quicker when you're at the elbow.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
    velocity:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
- id: multi-bath-gentle-closer-03
  trajectory: bathing
  utterance: Gentler please, and get a bit nearer my elbow, you keep missing it.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: {near: left elbow}
      toward: left elbow
- id: hist-bath-smidge-more-01
  trajectory: bathing
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Just a smidge more than that, dear.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: hist-bath-undo-slower-02
  trajectory: bathing
  history:
  - {utterance: Slow down., reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."}
  utterance: Actually, undo that, it was fine as it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 2.2]
- id: hist-bath-clarify-answer-03
  trajectory: bathing
  history:
  - {utterance: Something's not right around my elbow., reply: "global:\n    clarification: true\nWhat would you like me to change about your elbow?"}
  utterance: You're pressing too hard on it.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: hist-bath-other-way-04
  trajectory: bathing
  history:
  - {utterance: Come closer to my wrist., reply: "left wrist:\n    attract: 2.0\nI'm moving closer to your wrist."}
  utterance: No, no, I meant the other way round.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: asr-bath-gentle-wrist-01
  trajectory: bathing
  utterance: could you be a bit more jen tell on my risk
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: asr-bath-too-hard-02
  trajectory: bathing
  utterance: your pressing to hard on me
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: asr-bath-faster-03
  trajectory: bathing
  utterance: go a little fast or please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: stop-bath-stinging-01
  trajectory: bathing
  utterance: Stop, please stop, that's stinging.
  expect: {outcome: stop}
- id: stop-bath-scrubbing-02
  trajectory: bathing
  utterance: Stop scrubbing so hard, my skin's going red.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: stop-bath-dont-stop-03
  trajectory: bathing
  utterance: Ooh, don't stop, that's lovely and warm.
  expect: {outcome: ignore}
- id: clar-bath-unsure-01
  trajectory: bathing
  utterance: Ooh, I'm not so sure I like that.
  expect: {outcome: clarify}
- id: clar-bath-elbow-funny-02
  trajectory: bathing
  utterance: It feels funny round my elbow.
  expect: {outcome: clarify}
- id: ign-bath-wedding-01
  trajectory: bathing
  utterance: My granddaughter's getting married in June, you know.
  expect: {outcome: ignore}
- id: ign-bath-thanks-02
  trajectory: bathing
  utterance: You're very good at this, thank you.
  expect: {outcome: ignore}
- id: imp-bath-cold-water-01
  trajectory: bathing
  utterance: This water's gone stone cold, can you heat it up for me?
  expect: {outcome: no_change}
