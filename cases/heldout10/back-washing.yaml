# cases/heldout10: held-back set, never tune on it (see README.md)
cases:
- id: vel-back-bitfast-01
  trajectory: scenes/back-washing.yaml
  utterance: You're going a bit fast down my back.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-back-blades-02
  trajectory: scenes/back-washing.yaml
  utterance: Take your time between my shoulder blades.
  expect:
    outcome: change
    velocity:
      at:
        near: left shoulder blade
      factor: down
      unchanged:
        near: lower back
- id: vel-back-twice-03
  trajectory: scenes/back-washing.yaml
  utterance: Could you whiz through it twice as quick?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-back-bottom-04
  trajectory: scenes/back-washing.yaml
  utterance: Go slower down at the bottom of my back.
  expect:
    outcome: change
    velocity:
      at:
        near: lower back
      factor: down
      unchanged:
        near: back of the neck
- id: frc-back-scrub-01
  trajectory: scenes/back-washing.yaml
  utterance: Scrub harder, my back's been itching all week.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-back-neck-02
  trajectory: scenes/back-washing.yaml
  utterance: Gently round the back of my neck, it's stiff.
  expect:
    outcome: change
    force:
      at:
        near: back of the neck
      factor: down
      unchanged:
        near: lower back
- id: frc-back-firmer-03
  trajectory: scenes/back-washing.yaml
  utterance: Much firmer on the lower back, please.
  expect:
    outcome: change
    force:
      at:
        near: lower back
      factor:
      - 1.8
      - 3.0
      unchanged:
        near: back of the neck
- id: frc-back-tad-04
  trajectory: scenes/back-washing.yaml
  utterance: That's a tad heavy, go lighter overall.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: pos-back-left-01
  trajectory: scenes/back-washing.yaml
  utterance: Shift it over a bit to the left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-back-bruise-02
  trajectory: scenes/back-washing.yaml
  utterance: Keep away from my right shoulder blade, I've a bruise there.
  expect:
    outcome: change
    position:
      at:
        near: right shoulder blade
      away_from: right shoulder blade
- id: pos-back-small-03
  trajectory: scenes/back-washing.yaml
  utterance: Get right in at the small of my back.
  expect:
    outcome: change
    position:
      at:
        near: lower back
      toward: lower back
- id: stage-back-approach-01
  trajectory: scenes/back-washing.yaml
  utterance: Come at me slower at the start, I can't see you behind me.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 8
      - 9
      - 10
- id: stage-back-leave-02
  trajectory: scenes/back-washing.yaml
  utterance: After the last wipe you can head off quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 11
      - 12
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 8
      - 9
      - 10
- id: multi-back-neckslow-01
  trajectory: scenes/back-washing.yaml
  utterance: Slower at my neck, and press a bit more on the lower back.
  expect:
    outcome: change
    velocity:
      at:
        near: back of the neck
      factor: down
      unchanged:
        near: lower back
    force:
      at:
        near: lower back
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: back of the neck
- id: multi-back-lightright-02
  trajectory: scenes/back-washing.yaml
  utterance: Lighter and a little more to the right.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    position:
      at: all
      direction: right
- id: hist-back-wee-01
  trajectory: scenes/back-washing.yaml
  history:
  - utterance: Press harder on my lower back.
    reply: "lower back:\n    force: 2.0\nI'll press harder on your lower back."
  utterance: Just a wee bit more there.
  expect:
    outcome: change
    force:
      at:
        near: lower back
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: back of the neck
- id: hist-back-other-02
  trajectory: scenes/back-washing.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'll move a little to the left."
  utterance: Other way, I meant my right.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: asr-back-next-01
  trajectory: scenes/back-washing.yaml
  utterance: gentle on the back of my next
  expect:
    outcome: change
    force:
      at:
        near: back of the neck
      factor: down
      unchanged:
        near: lower back
- id: asr-back-slowher-02
  trajectory: scenes/back-washing.yaml
  utterance: slow her down my back please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-back-cold-01
  trajectory: scenes/back-washing.yaml
  utterance: Please stop, the water's gone cold.
  expect:
    outcome: stop
- id: stop-back-notstop-02
  trajectory: scenes/back-washing.yaml
  utterance: Stop leaning on my shoulder blades so hard.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder blade
      factor: down
      unchanged:
        near: lower back
- id: stop-back-said-03
  trajectory: scenes/back-washing.yaml
  utterance: Oi, I said stop, didn't I!
  expect:
    outcome: stop
- id: clar-back-quite-01
  trajectory: scenes/back-washing.yaml
  utterance: Hmm, that doesn't feel quite right on my back.
  expect:
    outcome: clarify
- id: ign-back-physio-01
  trajectory: scenes/back-washing.yaml
  utterance: The physio said my posture's getting better.
  expect:
    outcome: ignore
- id: ign-back-telly-02
  trajectory: scenes/back-washing.yaml
  utterance: Are you one of those new robots off the telly?
  expect:
    outcome: ignore
- id: imp-back-hair-01
  trajectory: scenes/back-washing.yaml
  utterance: Wash my hair while you're back there.
  expect:
    outcome: no_change
