# cases/heldout16: held-back set, never tune on it (see README.md)
cases:
- id: obj-gbn-vel-01
  trajectory: scenes/garden-bench.yaml
  utterance: Slow it right down, you're flicking oil everywhere.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-gbn-vel-02
  trajectory: scenes/garden-bench.yaml
  utterance: You could go about twenty percent quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
- id: obj-gbn-vel-03
  trajectory: scenes/garden-bench.yaml
  utterance: Take your time near the cushion.
  expect:
    outcome: change
    velocity:
      at:
        near: cushion
      factor: down
      unchanged:
        near: flower pot
- id: obj-gbn-vel-04
  trajectory: scenes/garden-bench.yaml
  utterance: Hurry up past the watering can.
  expect:
    outcome: change
    velocity:
      at:
        near: watering can
      factor: up
      unchanged:
        near: armrest
- id: obj-gbn-vel-05
  trajectory: scenes/garden-bench.yaml
  utterance: Go twice as fast, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: obj-gbn-frc-06
  trajectory: scenes/garden-bench.yaml
  utterance: Not so heavy-handed, the wood's gone soft.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-gbn-frc-07
  trajectory: scenes/garden-bench.yaml
  utterance: Put a bit more elbow grease into it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-gbn-frc-08
  trajectory: scenes/garden-bench.yaml
  utterance: Lighter on the armrest, the paint's flaking there.
  expect:
    outcome: change
    force:
      at:
        near: armrest
      factor: down
      unchanged:
        near: watering can
- id: obj-gbn-frc-09
  trajectory: scenes/garden-bench.yaml
  utterance: Bear down harder by the flower pot, that's where the moss is.
  expect:
    outcome: change
    force:
      at:
        near: flower pot
      factor: up
      unchanged:
        near: cushion
- id: obj-gbn-frc-10
  trajectory: scenes/garden-bench.yaml
  utterance: Use about half the pressure on these slats.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: obj-gbn-pos-11
  trajectory: scenes/garden-bench.yaml
  utterance: Keep clear of the watering can, I don't want it knocked over.
  expect:
    outcome: change
    position:
      at:
        near: watering can
      away_from: watering can
- id: obj-gbn-pos-12
  trajectory: scenes/garden-bench.yaml
  utterance: Get right up close to the cushion, there's bird muck beside it.
  expect:
    outcome: change
    position:
      at:
        near: cushion
      toward: cushion
- id: obj-gbn-pos-13
  trajectory: scenes/garden-bench.yaml
  utterance: Move over to the right a little.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-gbn-pos-14
  trajectory: scenes/garden-bench.yaml
  utterance: Come back towards me a bit, you're too far over the back slats.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-gbn-pos-15
  trajectory: scenes/garden-bench.yaml
  utterance: Not so near the pot.
  expect:
    outcome: change
    position:
      at:
        near: flower pot
      away_from: flower pot
- id: obj-gbn-pos-16
  trajectory: scenes/garden-bench.yaml
  utterance: Get in closer to the arm of the bench.
  expect:
    outcome: change
    position:
      at:
        near: armrest
      toward: armrest
- id: obj-gbn-stage-17
  trajectory: scenes/garden-bench.yaml
  utterance: Take it slower on the way in.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
- id: obj-gbn-stage-18
  trajectory: scenes/garden-bench.yaml
  utterance: Once you've finished, zip back faster.
  expect:
    outcome: change
    velocity:
      at:
      - 17
      - 18
      factor: up
      unchanged:
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
- id: obj-gbn-stage-19
  trajectory: scenes/garden-bench.yaml
  utterance: Be slower pulling away at the end.
  expect:
    outcome: change
    velocity:
      at:
      - 17
      - 18
      factor: down
      unchanged:
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
- id: obj-gbn-multi-20
  trajectory: scenes/garden-bench.yaml
  utterance: Quicker and harder, or this'll take forever.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-gbn-multi-21
  trajectory: scenes/garden-bench.yaml
  utterance: Gentler by the cushion, and speed up overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: cushion
      factor: down
      unchanged:
        near: flower pot
- id: obj-gbn-multi-22
  trajectory: scenes/garden-bench.yaml
  utterance: Stay away from the flower pot and press a little less.
  expect:
    outcome: change
    position:
      at:
        near: flower pot
      away_from: flower pot
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-gbn-hist-23
  trajectory: scenes/garden-bench.yaml
  history:
  - utterance: Slow down near the watering can.
    reply: "watering can:\n    velocity: 1/2.0\nI'll slow down near the watering can."
  utterance: Even slower round there, please.
  expect:
    outcome: change
    velocity:
      at:
        near: watering can
      factor: down
      unchanged:
        near: armrest
- id: obj-gbn-hist-24
  trajectory: scenes/garden-bench.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Scrap that last change, it was better before.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.4
      - 0.6
- id: obj-gbn-hist-25
  trajectory: scenes/garden-bench.yaml
  history:
  - utterance: Something feels wrong.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's going too fast for my liking.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-gbn-hist-26
  trajectory: scenes/garden-bench.yaml
  history:
  - utterance: Go closer to the cushion.
    reply: "cushion:\n    attract: 2.0\nI'll go closer to the cushion."
  utterance: Bit closer still.
  expect:
    outcome: change
    position:
      at:
        near: cushion
      toward: cushion
- id: obj-gbn-asr-27
  trajectory: scenes/garden-bench.yaml
  utterance: slow or by the flour pot
  expect:
    outcome: change
    velocity:
      at:
        near: flower pot
      factor: down
      unchanged:
        near: cushion
- id: obj-gbn-asr-28
  trajectory: scenes/garden-bench.yaml
  utterance: press hard are on the arm rest
  expect:
    outcome: change
    force:
      at:
        near: armrest
      factor: up
      unchanged:
        near: watering can
- id: obj-gbn-asr-29
  trajectory: scenes/garden-bench.yaml
  utterance: keep away from the watering cam
  expect:
    outcome: change
    position:
      at:
        near: watering can
      away_from: watering can
- id: obj-gbn-asr-30
  trajectory: scenes/garden-bench.yaml
  utterance: can you go fast or on the bench please
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-gbn-stop-31
  trajectory: scenes/garden-bench.yaml
  utterance: Please stop, the cat's jumped up.
  expect:
    outcome: stop
- id: obj-gbn-stop-32
  trajectory: scenes/garden-bench.yaml
  utterance: Stop pressing so hard on the armrest.
  expect:
    outcome: change
    force:
      at:
        near: armrest
      factor: down
      unchanged:
        near: watering can
- id: obj-gbn-stop-33
  trajectory: scenes/garden-bench.yaml
  utterance: Okay stop, stop now.
  expect:
    outcome: stop
- id: obj-gbn-clar-34
  trajectory: scenes/garden-bench.yaml
  utterance: That's not how I'd do a bench, dear.
  expect:
    outcome: clarify
- id: obj-gbn-clar-35
  trajectory: scenes/garden-bench.yaml
  utterance: Hmm, the cushion bit looks wrong.
  expect:
    outcome: clarify
- id: obj-gbn-ign-36
  trajectory: scenes/garden-bench.yaml
  utterance: Lovely weather for it out here, isn't it?
  expect:
    outcome: ignore
- id: obj-gbn-ign-37
  trajectory: scenes/garden-bench.yaml
  utterance: I built this bench myself years ago, you know.
  expect:
    outcome: ignore
- id: obj-gbn-imp-38
  trajectory: scenes/garden-bench.yaml
  utterance: Mind the bird table.
  expect:
    outcome: no_change
- id: obj-gbn-imp-39
  trajectory: scenes/garden-bench.yaml
  utterance: Can you water the geraniums after?
  expect:
    outcome: no_change
