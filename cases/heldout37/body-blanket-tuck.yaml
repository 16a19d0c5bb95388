# cases/heldout37: held-back set, never tune on it (see README.md)
cases:
- id: vel-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: Steady on, slow it down, I can barely keep up with you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: Can you go twice as quick?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: Just a tad faster, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-tuck-04
  trajectory: scenes/blanket-tuck.yaml
  utterance: Go nice and slow past my knee, it's the replaced one.
  expect:
    outcome: change
    velocity:
      at: &id002
        near: left knee
      factor: down
      unchanged: &id001
        near: left hip
- id: vel-tuck-05
  trajectory: scenes/blanket-tuck.yaml
  utterance: You can hurry up a bit down by my ankle.
  expect:
    outcome: change
    velocity:
      at: &id003
        near: left ankle
      factor: up
      unchanged: *id001
- id: frc-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: Tuck it in a bit firmer, it keeps slipping off.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: Not so tight round my knee.
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
      unchanged: *id003
- id: frc-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: Could you knock about a third off the pressure?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.72
- id: frc-tuck-04
  trajectory: scenes/blanket-tuck.yaml
  utterance: You're squashing my hip, go easy.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: frc-tuck-05
  trajectory: scenes/blanket-tuck.yaml
  utterance: Give it a good bit more oomph, it's not going under.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: pos-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: Don't come so close to my knee, it's swollen.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: left knee
- id: pos-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: Tuck in closer to my hip, there's a gap there.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left hip
- id: pos-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: Come further down my leg, it's still bunched up below the knee.
  expect:
    outcome: change
    position:
      at: *id002
      toward: left ankle
- id: pos-tuck-04
  trajectory: scenes/blanket-tuck.yaml
  utterance: Higher up my leg, towards the top of my thigh.
  expect:
    outcome: change
    position:
      at: *id002
      toward: left hip
- id: pos-tuck-05
  trajectory: scenes/blanket-tuck.yaml
  utterance: Keep well clear of my ankle, I've got a sore there.
  expect:
    outcome: change
    position:
      at: *id003
      away_from: left ankle
- id: pos-tuck-06
  trajectory: scenes/blanket-tuck.yaml
  utterance: Come in nearer my leg generally, you're tucking too far out.
  expect:
    outcome: change
    position:
      at: *id002
      toward: left knee
- id: stage-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: Once you're done, back off nice and slowly.
  expect:
    outcome: change
    velocity:
      at:
      - 11
      - 12
      - 13
      factor: down
      unchanged: &id004
      - 3
      - 4
      - 5
      - 8
      - 9
      - 10
- id: stage-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: Bit slower as you come towards me, you gave me a fright.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id004
- id: stage-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: No need to creep in at the beginning, come over quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged: *id004
- id: multi-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: Faster but softer.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: down
- id: multi-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: Go steady round my knee, and you can tuck it tighter overall.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged: *id001
    force:
      at: all
      factor: up
- id: multi-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: Ease up on my hip and don't get so close to it.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
      unchanged: *id002
    position:
      at: *id001
      away_from: left hip
- id: multi-tuck-04
  trajectory: scenes/blanket-tuck.yaml
  utterance: Halve how fast you go and halve how hard you push, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  history:
  - utterance: A bit firmer please.
    reply: "global:\n    force: 1.5\nI'm tucking a little more firmly."
  utterance: Go on, a touch firmer than that even.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: hist-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  history:
  - utterance: Quicker round my ankle.
    reply: "left ankle:\n    velocity: 2.0\nI'm going faster around your ankle."
  utterance: No, scrap that last one, it was better before.
  expect:
    outcome: change
    velocity:
      at: *id003
      factor: down
      unchanged: *id001
- id: hist-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  history:
  - utterance: Something's not right with my knee.
    reply: "global:\n    clarification: true\nWhat would you like me to change at your knee?"
  utterance: You're pressing on it too much.
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
      unchanged: *id003
- id: hist-tuck-04
  trajectory: scenes/blanket-tuck.yaml
  history:
  - utterance: Go slower.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: Oh, that's too slow now, bring it back up a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: go slow a round my knee
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged: *id001
- id: asr-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: tuck it in tied her
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: your squeezing my ankle to hard
  expect:
    outcome: change
    force:
      at: *id003
      factor: down
      unchanged: *id001
- id: asr-tuck-04
  trajectory: scenes/blanket-tuck.yaml
  utterance: keep away from my need please
  expect:
    outcome: change
    position:
      at: *id002
      away_from: left knee
- id: asr-tuck-05
  trajectory: scenes/blanket-tuck.yaml
  utterance: can you go quick a
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: stop-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: Stop, please, my leg's cramping.
  expect:
    outcome: stop
- id: stop-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: That's enough now, you can stop.
  expect:
    outcome: stop
- id: stop-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: Stop it! Stop!
  expect:
    outcome: stop
- id: stop-tuck-04
  trajectory: scenes/blanket-tuck.yaml
  utterance: Can you stop bumping into my knee every time?
  expect:
    outcome: change
    position:
      at: *id002
      away_from: left knee
- id: clar-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: That's not comfy.
  expect:
    outcome: clarify
- id: clar-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: Something's off around my ankle.
  expect:
    outcome: clarify
- id: clar-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: Er... I don't know, it's just weird.
  expect:
    outcome: clarify
- id: ign-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: Lovely and warm, this blanket.
  expect:
    outcome: ignore
- id: ign-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: What time's the physio coming today?
  expect:
    outcome: no_change
- id: ign-tuck-03
  trajectory: scenes/blanket-tuck.yaml
  utterance: My grandson bought me this in Blackpool.
  expect:
    outcome: ignore
- id: imp-tuck-01
  trajectory: scenes/blanket-tuck.yaml
  utterance: Tuck my right arm in as well.
  expect:
    outcome: no_change
- id: imp-tuck-02
  trajectory: scenes/blanket-tuck.yaml
  utterance: Can you warm the blanket up first?
  expect:
    outcome: no_change
