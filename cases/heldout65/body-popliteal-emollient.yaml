# cases/heldout65: held-back set, never tune on it (see README.md)
cases:
- id: vel-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: You can speed up, it's only cream.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Slow right down, would you, it's quite raw back there.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.6]
- id: vel-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Can you go roughly twenty per cent quicker?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: vel-kcr-04
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Take your time on the right knee, no need to hurry that one.
  expect:
    outcome: change
    velocity:
      at:
        near: back of the right knee
      factor: down
      unchanged:
        near: back of the left knee
- id: frc-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Rub it in a bit firmer, it's just sat there on top of the skin.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Ow, that's far too hard.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Lighter behind my left knee, that's the bad one.
  expect:
    outcome: change
    force:
      at:
        near: back of the left knee
      factor: down
      unchanged:
        near: back of the right knee
- id: frc-kcr-04
  trajectory: scenes/popliteal-emollient.yaml
  utterance: You can really press on the right one, it's only itchy, not sore.
  expect:
    outcome: change
    force:
      at:
        near: back of the right knee
      factor: up
      unchanged:
        near: back of the left knee
- id: frc-kcr-05
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Could you use about half the pressure you're using now?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Get right into the crease on my left knee, you're only skimming the edge of it.
  expect:
    outcome: change
    position:
      at:
        near: back of the left knee
      toward: back of the left knee
- id: pos-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Keep off the middle of the right one a bit, it's weeping.
  expect:
    outcome: change
    position:
      at:
        near: back of the right knee
      away_from: back of the right knee
- id: pos-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: On my left leg, work a bit further up, onto the back of the thigh.
  expect:
    outcome: change
    position:
      at:
        near: back of the left knee
      toward: left thigh
- id: pos-kcr-04
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Can you come down my right leg a little, towards the calf?
  expect:
    outcome: change
    position:
      at:
        near: back of the right knee
      toward: right calf
- id: pos-kcr-05
  trajectory: scenes/popliteal-emollient.yaml
  utterance: You're drifting down onto my calf on the left, keep up by the knee.
  expect:
    outcome: change
    position:
      at: [4, 6]
      away_from: left calf
- id: pos-kcr-06
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Don't go so close to the crease on the left, it stings.
  expect:
    outcome: change
    position:
      at:
        near: back of the left knee
      away_from: back of the left knee
- id: stage-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Come in a lot slower from the side, that arm makes me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [0.3, 0.6]
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: stage-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Crossing over to the other leg you can be quicker.
  expect:
    outcome: change
    velocity:
      at: [7, 8]
      factor: up
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: stage-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: When you're finished, back off nice and slowly.
  expect:
    outcome: change
    velocity:
      at: [14, 15]
      factor: down
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: stage-kcr-04
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Coming over to me at the start, you can be a bit brisker.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [1.05, 1.6]
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: multi-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Slower and gentler with him, please, it's making him wince.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Harder on the left knee, and speed the whole thing up.
  expect:
    outcome: change
    force:
      at:
        near: back of the left knee
      factor: up
      unchanged:
        near: back of the right knee
    velocity:
      at: all
      factor: up
- id: multi-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Go a bit easier on the right one and further up toward the thigh on that side.
  expect:
    outcome: change
    force:
      at:
        near: back of the right knee
      factor: down
      unchanged:
        near: back of the left knee
    position:
      at:
        near: back of the right knee
      toward: right thigh
- id: multi-kcr-04
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Slow down on the left knee and press harder on the right.
  expect:
    outcome: change
    velocity:
      at:
        near: back of the left knee
      factor: down
      unchanged:
        near: back of the right knee
    force:
      at:
        near: back of the right knee
      factor: up
      unchanged:
        near: back of the left knee
- id: hist-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Ooh, too much, back down a bit.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  history:
  - utterance: Gentler behind my knee.
    reply: "back of the right knee:\n    force: 1/2.0\nI'll be gentler behind your right knee."
  utterance: No, the left one, not the right!
  expect:
    outcome: change
    force:
      at:
        near: back of the left knee
      factor: down
- id: hist-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  history:
  - utterance: Go a little slower.
    reply: "global:\n    velocity: 1/1.3\nI'm going a little slower."
  utterance: Yep, same again.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-kcr-04
  trajectory: scenes/popliteal-emollient.yaml
  history:
  - utterance: Hmm, I don't like that.
    reply: "global:\n    clarification: true\nWhat don't you like about it?"
  utterance: You're going at it too fast behind the left knee.
  expect:
    outcome: change
    velocity:
      at:
        near: back of the left knee
      factor: down
      unchanged:
        near: back of the right knee
- id: hist-kcr-05
  trajectory: scenes/popliteal-emollient.yaml
  history:
  - utterance: Rub a bit faster.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Actually no, go back to the speed you had.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.75]
- id: asr-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: could you press a little hard are behind my left knee
  expect:
    outcome: change
    force:
      at:
        near: back of the left knee
      factor: up
      unchanged:
        near: back of the right knee
- id: asr-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: go slow or on the back of my right knee
  expect:
    outcome: change
    velocity:
      at:
        near: back of the right knee
      factor: down
      unchanged:
        near: back of the left knee
- id: asr-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: that's to rough on my left knee
  expect:
    outcome: change
    force:
      at:
        near: back of the left knee
      factor: down
      unchanged:
        near: back of the right knee
- id: asr-kcr-04
  trajectory: scenes/popliteal-emollient.yaml
  utterance: can you go up a bit more onto the left tie
  expect:
    outcome: change
    position:
      at:
        near: back of the left knee
      toward: left thigh
- id: stop-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Stop, stop, ooh, that really stings!
  expect:
    outcome: stop
- id: stop-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Can you stop for a minute? I need to turn over.
  expect:
    outcome: stop
- id: stop-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Right, that's plenty, stop now please.
  expect:
    outcome: stop
- id: stop-kcr-04
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Don't stop, it's helping, just a bit softer on the left.
  expect:
    outcome: change
    force:
      at:
        near: back of the left knee
      factor: down
      unchanged:
        near: back of the right knee
- id: clar-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Eh, that's a funny feeling.
  expect:
    outcome: clarify
- id: clar-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: My right knee's not happy.
  expect:
    outcome: clarify
- id: clar-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Nah, that's not it at all.
  expect:
    outcome: clarify
- id: ign-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: The cat's asleep on the windowsill again.
  expect:
    outcome: ignore
- id: ign-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: It always flares up after we've been on holiday.
  expect:
    outcome: ignore
- id: ign-kcr-03
  trajectory: scenes/popliteal-emollient.yaml
  utterance: What time's my daughter coming?
  expect:
    outcome: no_change
- id: imp-kcr-01
  trajectory: scenes/popliteal-emollient.yaml
  utterance: Can you warm the cream up a bit first? It's freezing.
  expect:
    outcome: no_change
- id: imp-kcr-02
  trajectory: scenes/popliteal-emollient.yaml
  utterance: While you're at it, do the insides of my elbows as well.
  expect:
    outcome: no_change
