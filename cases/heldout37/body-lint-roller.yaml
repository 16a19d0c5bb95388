# cases/heldout37: held-back set, never tune on it (see README.md)
cases:
- id: vel-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: Could you speed it up a touch, love? We'll be here all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: Whoa, that's a bit quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: Go about half the speed you're going now.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: vel-lint-04
  trajectory: scenes/lint-roller.yaml
  utterance: Take it much slower around my elbow, it's ever so bony there.
  expect:
    outcome: change
    velocity:
      at: &id002
        near: left elbow
      factor: down
      unchanged: &id001
        near: left shoulder
- id: vel-lint-05
  trajectory: scenes/lint-roller.yaml
  utterance: You can zip along a lot quicker than that, I don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: Press a bit harder, it's not picking the fluff up.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: Ooh, gentler on my shoulder, that's my bad one.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: frc-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: You're pushing that roller into me far too hard.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-lint-04
  trajectory: scenes/lint-roller.yaml
  utterance: Lean on it a little more by the elbow, there's dog hair all round there.
  expect:
    outcome: change
    force:
      at: *id002
      factor: up
      unchanged: *id001
- id: frc-lint-05
  trajectory: scenes/lint-roller.yaml
  utterance: Ease off the pressure, would you.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: Keep away from my shoulder a bit, it's tender after the jab.
  expect:
    outcome: change
    position:
      at: *id001
      away_from: left shoulder
- id: pos-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: Come in closer to the elbow, you're missing the bottom of the sleeve.
  expect:
    outcome: change
    position:
      at: *id002
      toward: left elbow
- id: pos-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: Go further up my arm, right up to the top.
  expect:
    outcome: change
    position:
      at: *id002
      toward: left shoulder
- id: pos-lint-04
  trajectory: scenes/lint-roller.yaml
  utterance: Could you work a bit lower down my arm as well? The cuff's covered in fluff.
  expect:
    outcome: change
    position:
      at: *id002
      toward: left wrist
- id: pos-lint-05
  trajectory: scenes/lint-roller.yaml
  utterance: Move it a touch to the left, you're right on the seam.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-lint-06
  trajectory: scenes/lint-roller.yaml
  utterance: Bring it up a little higher, you're too low down on me.
  expect:
    outcome: change
    position:
      at: *id002
      direction: up
- id: stage-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: When you pull away afterwards, could you do it slower? It makes me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      - 15
      factor: down
      unchanged: &id003
      - 3
      - 4
      - 7
      - 8
      - 11
      - 12
- id: stage-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: You can come at me a bit quicker at the start, it's only the rolling bit that needs care.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged: *id003
- id: stage-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: Don't dawdle on the way back out.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      - 15
      factor: up
      unchanged: *id003
- id: multi-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: Slower, and press in a bit more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: multi-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: Lighter on the shoulder, but you can go faster overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: multi-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: Shift over to the right an inch or so and don't press so hard.
  expect:
    outcome: change
    position:
      at: all
      direction: right
    force:
      at: all
      factor: down
- id: multi-lint-04
  trajectory: scenes/lint-roller.yaml
  utterance: Quicker when you come in, and go softer round my elbow.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged: *id003
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: hist-lint-01
  trajectory: scenes/lint-roller.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Can you take it down another notch? Still feels rushed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-lint-02
  trajectory: scenes/lint-roller.yaml
  history:
  - utterance: Softer by my shoulder.
    reply: "left shoulder:\n    force: 1/2.0\nI'll be gentler at your shoulder."
  utterance: Hmm, on second thoughts, put my shoulder back the way you had it.
  expect:
    outcome: change
    force:
      at: *id001
      factor: up
      unchanged: *id002
- id: hist-lint-03
  trajectory: scenes/lint-roller.yaml
  history:
  - utterance: That's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's the speed. You're rushing it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-lint-04
  trajectory: scenes/lint-roller.yaml
  history:
  - utterance: Come closer to my elbow.
    reply: "left elbow:\n    attract: 2.0\nI'm moving closer to your elbow."
  utterance: No, sorry, I meant my shoulder.
  expect:
    outcome: change
    position:
      at:
        closest: left shoulder
        count: 3
      toward: left shoulder
- id: asr-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: can you go slow or by my elbow
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged: *id001
- id: asr-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: press hard are on my shoulder bit
  expect:
    outcome: change
    force:
      at: *id001
      factor: up
      unchanged: *id002
- id: asr-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: could you be a bit more gentile
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-lint-04
  trajectory: scenes/lint-roller.yaml
  utterance: go fast her please
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-lint-05
  trajectory: scenes/lint-roller.yaml
  utterance: shift it a bit to the lift
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: stop-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: Stop, stop, it's caught my necklace.
  expect:
    outcome: stop
- id: stop-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: Can you stop now please, that's plenty.
  expect:
    outcome: stop
- id: stop-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: Okay hold on, stop a sec.
  expect:
    outcome: stop
- id: stop-lint-04
  trajectory: scenes/lint-roller.yaml
  utterance: You can stop leaning on my elbow so much.
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: clar-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: Ooh, I dunno about this, love.
  expect:
    outcome: clarify
- id: clar-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: My shoulder feels a bit peculiar when you do that.
  expect:
    outcome: clarify
- id: clar-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: No, no, not like that, pet.
  expect:
    outcome: clarify
- id: ign-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: This jumper was my sister's, you know.
  expect:
    outcome: ignore
- id: ign-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: Margaret, did you remember to feed the cat?
  expect:
    outcome: ignore
- id: ign-lint-03
  trajectory: scenes/lint-roller.yaml
  utterance: Ooh, I'll look smart for the wedding now.
  expect:
    outcome: ignore
- id: imp-lint-01
  trajectory: scenes/lint-roller.yaml
  utterance: Do the back of my trousers as well while you're at it.
  expect:
    outcome: no_change
- id: imp-lint-02
  trajectory: scenes/lint-roller.yaml
  utterance: Can you peel a fresh sticky sheet off that roller first?
  expect:
    outcome: no_change
