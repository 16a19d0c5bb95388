# cases/heldout17: held-back set, never tune on it (see README.md)
cases:
- id: vel-thk-slower-01
  trajectory: scenes/thigh-knead.yaml
  utterance: Could you slow it down just a touch for me, pet?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-thk-faster-02
  trajectory: scenes/thigh-knead.yaml
  utterance: Get a move on with the rubbing, we'll be here till teatime.
  expect:
    outcome: change
    velocity:
      at:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      factor: up
- id: vel-thk-slower-03
  trajectory: scenes/thigh-knead.yaml
  utterance: Whoa, that's far too quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-thk-knee-04
  trajectory: scenes/thigh-knead.yaml
  utterance: Take it slower round the knee, it's my bad one.
  expect:
    outcome: change
    velocity:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right hip
- id: vel-thk-pct-05
  trajectory: scenes/thigh-knead.yaml
  utterance: Speed it up by about fifty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.4
      - 1.6
- id: frc-thk-harder-01
  trajectory: scenes/thigh-knead.yaml
  utterance: You can dig in a bit deeper, the muscle's really tight.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-thk-soft-02
  trajectory: scenes/thigh-knead.yaml
  utterance: Ow, ease off, that's sore.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-thk-hip-03
  trajectory: scenes/thigh-knead.yaml
  utterance: Not so hard up by my hip, there's a bruise there.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
      unchanged:
        near: right knee
- id: frc-thk-knee-04
  trajectory: scenes/thigh-knead.yaml
  utterance: Press a little firmer just above the knee.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: up
      unchanged:
        near: right hip
- id: frc-thk-half-05
  trajectory: scenes/thigh-knead.yaml
  utterance: Can you cut the pressure in half on my leg?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: pos-thk-up-01
  trajectory: scenes/thigh-knead.yaml
  utterance: Work a bit further up the thigh, towards the hip.
  expect:
    outcome: change
    position:
      at:
        near: right thigh
      toward: right hip
- id: pos-thk-away-02
  trajectory: scenes/thigh-knead.yaml
  utterance: Keep away from the knee cap, it's tender.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      away_from: right knee
- id: pos-thk-closer-03
  trajectory: scenes/thigh-knead.yaml
  utterance: Come in closer to the knee, that's where it aches.
  expect:
    outcome: change
    position:
      at:
        near: right thigh
      toward: right knee
- id: pos-thk-stophere-04
  trajectory: scenes/thigh-knead.yaml
  utterance: Stop going so near my hip bone.
  expect:
    outcome: change
    position:
      at:
        near: right hip
      away_from: right hip
- id: stage-thk-in-01
  trajectory: scenes/thigh-knead.yaml
  utterance: Come in more slowly when you start, I get jumpy.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 1
      - 2
      factor: down
      unchanged:
        near: right thigh
- id: stage-thk-out-02
  trajectory: scenes/thigh-knead.yaml
  utterance: You can whip away quicker once you're done.
  expect:
    outcome: change
    velocity:
      at: &id001
      - 10
      - 11
      factor: up
      unchanged:
        near: right thigh
- id: stage-thk-out-03
  trajectory: scenes/thigh-knead.yaml
  utterance: Go slower as you pull away from my leg at the end.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: down
      unchanged:
        near: right thigh
- id: stage-thk-in-04
  trajectory: scenes/thigh-knead.yaml
  utterance: Don't hang about on the way in, it's the rubbing I want slow.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: up
      unchanged:
        near: right thigh
- id: multi-thk-01
  trajectory: scenes/thigh-knead.yaml
  utterance: Slower, and a lot gentler on the old leg, please.
  expect:
    outcome: change
    velocity:
      at:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      factor: down
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: multi-thk-02
  trajectory: scenes/thigh-knead.yaml
  utterance: Quicker overall, but softer at the knee.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right hip
- id: multi-thk-03
  trajectory: scenes/thigh-knead.yaml
  utterance: Harder on the top of the thigh by the hip and slow down there too.
  expect:
    outcome: change
    velocity:
      at:
        near: right hip
      factor: down
      unchanged:
        near: right knee
    force:
      at:
        near: right hip
      factor: up
      unchanged:
        near: right knee
- id: multi-thk-04
  trajectory: scenes/thigh-knead.yaml
  utterance: Bit firmer and a bit faster, it's lovely.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-thk-more-01
  trajectory: scenes/thigh-knead.yaml
  history:
  - utterance: Firmer, please.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Go on, a smidge more than that.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: hist-thk-undo-02
  trajectory: scenes/thigh-knead.yaml
  history:
  - utterance: Slow right down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: No, no, put the speed back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-thk-answer-03
  trajectory: scenes/thigh-knead.yaml
  history:
  - utterance: Something's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's pressing too hard, that's what.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-thk-meant-04
  trajectory: scenes/thigh-knead.yaml
  history:
  - utterance: Lighter at my knee.
    reply: "right knee:\n    force: 1/2.0\nI'll be lighter at your knee."
  utterance: Sorry, I meant the hip, not the knee.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
- id: asr-thk-01
  trajectory: scenes/thigh-knead.yaml
  utterance: slow were on the thy please
  expect:
    outcome: change
    velocity:
      at:
        near: right thigh
      factor: down
- id: asr-thk-02
  trajectory: scenes/thigh-knead.yaml
  utterance: less press sure on the nee
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right hip
- id: asr-thk-03
  trajectory: scenes/thigh-knead.yaml
  utterance: go a bit fast her
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-thk-04
  trajectory: scenes/thigh-knead.yaml
  utterance: harder near the hip pleas
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: up
      unchanged:
        near: right knee
- id: stop-thk-01
  trajectory: scenes/thigh-knead.yaml
  utterance: Stop, stop, you're hurting my leg!
  expect:
    outcome: stop
- id: stop-thk-02
  trajectory: scenes/thigh-knead.yaml
  utterance: Please stop now, that's plenty for my leg.
  expect:
    outcome: stop
- id: stop-thk-03
  trajectory: scenes/thigh-knead.yaml
  utterance: Could you stop for a second, my phone's going.
  expect:
    outcome: stop
- id: stop-thk-not-04
  trajectory: scenes/thigh-knead.yaml
  utterance: Stop pushing so hard on me.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-thk-not-05
  trajectory: scenes/thigh-knead.yaml
  utterance: You can stop worrying, I'm fine with it.
  expect:
    outcome: ignore
- id: clar-thk-01
  trajectory: scenes/thigh-knead.yaml
  utterance: Mm, no, that's not quite it.
  expect:
    outcome: clarify
- id: clar-thk-02
  trajectory: scenes/thigh-knead.yaml
  utterance: Something feels funny round my knee.
  expect:
    outcome: clarify
- id: clar-thk-03
  trajectory: scenes/thigh-knead.yaml
  utterance: I'm not sure I like what it's doing to my leg.
  expect:
    outcome: clarify
- id: ign-thk-01
  trajectory: scenes/thigh-knead.yaml
  utterance: My grandson's coming round later.
  expect:
    outcome: ignore
- id: ign-thk-02
  trajectory: scenes/thigh-knead.yaml
  utterance: Is it raining out there still?
  expect:
    outcome: no_change
- id: ign-thk-03
  trajectory: scenes/thigh-knead.yaml
  utterance: Ooh, that's the spot.
  expect:
    outcome: ignore
- id: imp-thk-01
  trajectory: scenes/thigh-knead.yaml
  utterance: Can you do my ankle next?
  expect:
    outcome: no_change
- id: imp-thk-02
  trajectory: scenes/thigh-knead.yaml
  utterance: Warm the oil up a bit, would you?
  expect:
    outcome: no_change
- id: imp-thk-03
  trajectory: scenes/thigh-knead.yaml
  utterance: Rub my shoulders while you're at it.
  expect:
    outcome: no_change
