# cases/heldout28: held-back set, never tune on it (see README.md)
cases:
- id: vel-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: You're winding that on too fast for me to keep up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: Could you speed up a little? My leg's getting stiff.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: That's painfully slow, go much quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: Go a bit slower round the ankle, it's swollen.
  expect:
    outcome: change
    velocity:
      at:
        near: left ankle
      factor:
      - 0.6
      - 0.95
      unchanged:
        near: left knee
- id: frc-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: Ooh, that's a bit tight.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: It needs to be snugger than that or it'll slip down.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: Not so tight over the knee, please.
  expect:
    outcome: change
    force:
      at:
        near: left knee
      factor: down
      unchanged:
        near: left ankle
- id: frc-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: Cut the tension by about a third.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.72
- id: pos-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: Keep the bandage well away from my knee, I've a sore there.
  expect:
    outcome: change
    position:
      at:
        near: left knee
      away_from: left knee
- id: pos-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: Come in closer around the ankle bone.
  expect:
    outcome: change
    position:
      at:
        near: left ankle
      toward: left ankle
- id: pos-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: Start further down, right by my toes.
  expect:
    outcome: change
    position:
      at:
        near: left foot
      toward: left foot
- id: pos-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: Carry it further up my leg, towards the knee.
  expect:
    outcome: change
    position:
      at:
        near: left ankle
      toward: left knee
- id: stage-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: On your way in, come a bit slower so I can see you.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 1
      - 2
      factor:
      - 0.6
      - 0.95
      unchanged: &id001
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: stage-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: You can whizz off faster once you're done.
  expect:
    outcome: change
    velocity:
      at: &id003
      - 9
      - 10
      factor: up
      unchanged: *id001
- id: stage-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: Don't rush towards my leg at the start.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged: *id001
- id: stage-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: When you're pulling away afterwards, slow it right down.
  expect:
    outcome: change
    velocity:
      at: *id003
      factor:
      - 0.33
      - 0.6
      unchanged: *id001
- id: multi-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: Looser and slower, please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    velocity:
      at: all
      factor: down
- id: multi-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: Tighter round my ankle, and you can go a bit quicker.
  expect:
    outcome: change
    force:
      at:
        near: left ankle
      factor: up
      unchanged:
        near: left knee
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: Ease up on the knee and keep away from it a touch.
  expect:
    outcome: change
    force:
      at:
        near: left knee
      factor: down
      unchanged:
        near: left ankle
    position:
      at:
        near: left knee
      away_from: left knee
- id: multi-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: Much slower on the way in, and lighter on my foot.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor:
      - 0.3
      - 0.6
      unchanged: *id001
    force:
      at:
        near: left foot
      factor: down
      unchanged:
        near: left ankle
- id: hist-wrap-01
  trajectory: scenes/bandage.yaml
  history:
  - utterance: Go a little faster.
    reply: "global:\n    velocity: 1.3\nI'm going a little faster."
  utterance: Bit more than that, if you can.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-wrap-02
  trajectory: scenes/bandage.yaml
  history:
  - utterance: Tighter on my foot.
    reply: "left foot:\n    force: 2.0\nI'm wrapping tighter on your foot."
  utterance: Actually, undo that, it was fine before.
  expect:
    outcome: change
    force:
      at:
        near: left foot
      factor:
      - 0.4
      - 0.8
      unchanged:
        near: left ankle
- id: hist-wrap-03
  trajectory: scenes/bandage.yaml
  history:
  - utterance: Less tight on my ankle.
    reply: "left ankle:\n    force: 1/2.0\nI'll wrap more loosely at your ankle."
  utterance: No, sorry, I meant my knee.
  expect:
    outcome: change
    force:
      at:
        near: left knee
      factor: down
      unchanged:
        near: left foot
- id: hist-wrap-04
  trajectory: scenes/bandage.yaml
  history:
  - utterance: Hmm, my ankle doesn't like that.
    reply: "global:\n    clarification: true\nWhat would you like me to change at your ankle?"
  utterance: It's too tight there.
  expect:
    outcome: change
    force:
      at:
        near: left ankle
      factor: down
      unchanged:
        near: left knee
- id: asr-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: its two tight loosen it off a bit
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: slow down around my uncle
  expect:
    outcome: change
    velocity:
      at:
        near: left ankle
      factor: down
      unchanged:
        near: left knee
- id: asr-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: you can go fast or now I'm settled
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: gentler on my need please
  expect:
    outcome: change
    force:
      at:
        near: left knee
      factor: down
      unchanged:
        near: left ankle
- id: stop-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: Stop, that's pinching!
  expect:
    outcome: stop
- id: stop-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: Can you stop please, I need the loo.
  expect:
    outcome: stop
- id: stop-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: Stop going so near my knee.
  expect:
    outcome: change
    position:
      at:
        near: left knee
      away_from: left knee
- id: stop-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: Stop wrapping it so tight round my foot.
  expect:
    outcome: change
    force:
      at:
        near: left foot
      factor: down
      unchanged:
        near: left knee
- id: clar-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: That's not very comfy.
  expect:
    outcome: clarify
- id: clar-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: Something's off with my knee now.
  expect:
    outcome: clarify
- id: clar-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: Oh dear, I'm not sure about this.
  expect:
    outcome: clarify
- id: clar-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: It feels odd round the ankle.
  expect:
    outcome: clarify
- id: ign-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: My sister had one of these on after her operation.
  expect:
    outcome: ignore
- id: ign-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: Was that the doorbell just now?
  expect:
    outcome: ignore
- id: ign-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: They said on the radio it'd rain later.
  expect:
    outcome: ignore
- id: ign-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: Thank you, you're ever so good.
  expect:
    outcome: ignore
- id: imp-wrap-01
  trajectory: scenes/bandage.yaml
  utterance: Could you do my right leg as well after?
  expect:
    outcome: no_change
- id: imp-wrap-02
  trajectory: scenes/bandage.yaml
  utterance: Make the bandage a bit warmer.
  expect:
    outcome: no_change
- id: imp-wrap-03
  trajectory: scenes/bandage.yaml
  utterance: Can you check my blood pressure while you're there?
  expect:
    outcome: no_change
- id: imp-wrap-04
  trajectory: scenes/bandage.yaml
  utterance: Mind my hip while you're doing that.
  expect:
    outcome: no_change
