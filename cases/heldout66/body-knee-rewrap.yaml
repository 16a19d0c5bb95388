# cases/heldout66: held-back set, never tune on it (see README.md)
cases:
- id: vel-knee-quicker-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: Could you get a move on a little? I've got the physio coming at eleven.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-knee-kneecap-slow-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: Much slower as you go over the kneecap, it's still tender from the op.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: [0.33, 0.56]
      unchanged: {near: right thigh}
- id: vel-knee-rushing-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: Steady on, you're rushing it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-knee-twice-04
  trajectory: scenes/knee-rewrap.yaml
  utterance: Honestly, you could do it at double that speed and I'd be fine.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.85, 2.1]
- id: vel-knee-thigh-quicker-05
  trajectory: scenes/knee-rewrap.yaml
  utterance: You can go a touch quicker on the thigh bit, that part's fine.
  expect:
    outcome: change
    velocity:
      at: {near: right thigh}
      factor: [1.05, 1.7]
      unchanged: {near: right shin}
- id: frc-knee-digging-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: It's digging in over my kneecap, ease off there.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right shin}
- id: frc-knee-firmer-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: You could press a fair bit firmer, I can barely feel it through the bandage.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-knee-shin-light-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: Lighter on the shin bone please, I bruise like a peach.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
      unchanged: {near: right knee}
- id: frc-knee-third-04
  trajectory: scenes/knee-rewrap.yaml
  utterance: Knock the pressure down by about a third.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: frc-knee-thigh-lean-05
  trajectory: scenes/knee-rewrap.yaml
  utterance: Really lean into it on the thigh, that's where it keeps slipping.
  expect:
    outcome: change
    force:
      at: {near: right thigh}
      factor: [1.5, 3.0]
      unchanged: {near: right shin}
- id: pos-knee-off-kneecap-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: Keep off the kneecap a bit, that's where they operated.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: pos-knee-up-to-knee-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: You're too far down my shin, come up nearer the knee.
  expect:
    outcome: change
    position:
      at: {near: right shin}
      toward: right knee
- id: pos-knee-onto-thigh-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: Can you work a bit higher up onto my thigh?
  expect:
    outcome: change
    position:
      at: {near: right knee}
      toward: right thigh
- id: pos-knee-left-04
  trajectory: scenes/knee-rewrap.yaml
  utterance: Shift the whole lot a smidge to my left.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      direction: left
- id: pos-knee-right-05
  trajectory: scenes/knee-rewrap.yaml
  utterance: Come over to the right a bit, you keep catching the inside of my knee.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      direction: right
- id: pos-knee-ankle-06
  trajectory: scenes/knee-rewrap.yaml
  utterance: Start a bit lower down, closer to my ankle.
  expect:
    outcome: change
    position:
      at: {near: right shin}
      toward: right ankle
- id: stage-knee-out-quick-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: On the way out, don't hang about, just get clear of me quickly.
  expect:
    outcome: change
    velocity:
      at: [23, 24]
      factor: up
      unchanged: &id001 [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 17, 18, 19, 20, 21]
- id: stage-knee-coming-in-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: When you're coming in towards my leg, slow down, it makes me flinch.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: stage-knee-pull-away-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: Pull away more slowly once you're done with my leg.
  expect:
    outcome: change
    velocity:
      at: [23, 24]
      factor: down
      unchanged: *id001
- id: multi-knee-slow-light-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: Slower, and a bit lighter too.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-knee-kneecap-thigh-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: Take the kneecap slower but press harder on the thigh.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right thigh}
    force:
      at: {near: right thigh}
      factor: up
      unchanged: {near: right shin}
- id: multi-knee-quicker-right-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: Bit quicker overall, and nudge it over to my right.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: right knee}
      direction: right
- id: multi-knee-gentle-closer-04
  trajectory: scenes/knee-rewrap.yaml
  utterance: Gentler please, and stay closer to the kneecap.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: {near: right knee}
      toward: right knee
- id: hist-knee-more-thigh-01
  trajectory: scenes/knee-rewrap.yaml
  history:
  - {utterance: Press a bit harder on my thigh., reply: "right thigh:\n    force: 1.5\nI'm pressing a little harder\
      \ on your thigh."}
  utterance: Ooh yes, and then a wee bit more on top of that.
  expect:
    outcome: change
    force:
      at: {near: right thigh}
      factor: up
      unchanged: {near: right shin}
- id: hist-knee-undo-speed-02
  trajectory: scenes/knee-rewrap.yaml
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Hmm no, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: hist-knee-answer-heavy-03
  trajectory: scenes/knee-rewrap.yaml
  history:
  - {utterance: That doesn't feel right on my knee., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change at your knee?"}
  utterance: It's just too heavy-handed there.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
- id: hist-knee-other-way-04
  trajectory: scenes/knee-rewrap.yaml
  history:
  - {utterance: Move it a little to my left., reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little\
      \ to your left."}
  utterance: Wrong way, love, I meant the opposite side.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      direction: right
- id: hist-knee-meant-thigh-05
  trajectory: scenes/knee-rewrap.yaml
  history:
  - {utterance: Slow down on my shin., reply: "right shin:\n    velocity: 1/2.0\nI'm slowing down at your shin."}
  utterance: Sorry, I meant the thigh, not the shin.
  expect:
    outcome: change
    velocity:
      at: {near: right thigh}
      factor: down
- id: asr-knee-slow-or-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: can you go slow or over the knee cap
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
- id: asr-knee-farmer-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: press farmer on the thigh please
  expect:
    outcome: change
    force:
      at: {near: right thigh}
      factor: up
- id: asr-knee-pleasure-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: less pleasure on my shin please it's sore
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
- id: asr-knee-lift-04
  trajectory: scenes/knee-rewrap.yaml
  utterance: move it a bit more to the lift
  expect:
    outcome: change
    position:
      at: {near: right knee}
      direction: left
- id: stop-knee-catching-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: Stop, stop, that's catching my knee!
  expect: {outcome: stop}
- id: stop-knee-thatll-do-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: That's plenty for today, stop now please.
  expect: {outcome: stop}
- id: stop-knee-hurting-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: Can you stop? It's really hurting.
  expect: {outcome: stop}
- id: stop-knee-not-pressing-04
  trajectory: scenes/knee-rewrap.yaml
  utterance: Stop pressing so hard on my shin.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
- id: clar-knee-funny-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: Ooh, that feels a bit funny around my knee.
  expect: {outcome: clarify}
- id: clar-knee-nurse-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: Mm, no, that's not how the nurse does it.
  expect: {outcome: clarify}
- id: clar-knee-shin-off-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: Something's off with the way you're doing my shin.
  expect: {outcome: clarify}
- id: ign-knee-swelling-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: The swelling's gone right down since Tuesday, you know.
  expect: {outcome: ignore}
- id: ign-knee-chilly-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: Is it me or is it chilly in here?
  expect: {outcome: no_change}
- id: ign-knee-daughter-03
  trajectory: scenes/knee-rewrap.yaml
  utterance: My daughter reckons I should've had the other one done at the same time.
  expect: {outcome: ignore}
- id: imp-knee-left-ankle-01
  trajectory: scenes/knee-rewrap.yaml
  utterance: Could you do my left ankle while you're down there?
  expect: {outcome: no_change}
- id: imp-knee-elbow-02
  trajectory: scenes/knee-rewrap.yaml
  utterance: Mind my elbow, it's the arthritic one.
  expect: {outcome: no_change}
