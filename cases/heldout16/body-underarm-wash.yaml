# cases/heldout16: held-back set, never tune on it (see README.md)
cases:
- id: vel-pit-slower-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Slow down, would you, it tickles.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-pit-quicker-02
  trajectory: scenes/underarm-wash.yaml
  utterance: You could be a little bit quicker about it.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-pit-twenty-03
  trajectory: scenes/underarm-wash.yaml
  utterance: Go about twenty percent slower under there.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.77
      - 0.83
- id: vel-pit-armpit-04
  trajectory: scenes/underarm-wash.yaml
  utterance: Quicker under the arm, it's ticklish, get it over with.
  expect:
    outcome: change
    velocity:
      at:
        near: left armpit
      factor: up
      unchanged:
        near: left waist
- id: vel-pit-waist-05
  trajectory: scenes/underarm-wash.yaml
  utterance: Slower down by my waist.
  expect:
    outcome: change
    velocity:
      at:
        near: left waist
      factor: down
      unchanged:
      - 3
      - 8
      - 13
- id: frc-pit-harder-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Scrub a bit harder, I've been sweating all day.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-pit-waytoo-02
  trajectory: scenes/underarm-wash.yaml
  utterance: Way too rough, that's raw.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-pit-armpit-03
  trajectory: scenes/underarm-wash.yaml
  utterance: Softer in the armpit, it's sensitive after shaving.
  expect:
    outcome: change
    force:
      at:
        near: left armpit
      factor: down
      unchanged:
        near: left waist
- id: frc-pit-waist-04
  trajectory: scenes/underarm-wash.yaml
  utterance: More pressure on my side by the waist.
  expect:
    outcome: change
    force:
      at:
        near: left waist
      factor: up
      unchanged:
      - 3
      - 8
      - 13
- id: frc-pit-halve-05
  trajectory: scenes/underarm-wash.yaml
  utterance: Halve the pressure on the cloth, will you.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.48
      - 0.52
- id: pos-pit-closer-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Get right into the armpit, you're missing it.
  expect:
    outcome: change
    position:
      at:
        near: left armpit
      toward: left armpit
- id: pos-pit-awaywaist-02
  trajectory: scenes/underarm-wash.yaml
  utterance: Keep off my waist a bit, I've a sore there.
  expect:
    outcome: change
    position:
      at:
        near: left waist
      away_from: left waist
- id: pos-pit-down-03
  trajectory: scenes/underarm-wash.yaml
  utterance: Go further down my side, towards the waist.
  expect:
    outcome: change
    position:
      at:
        near: left armpit
      toward: left waist
- id: pos-pit-notclose-04
  trajectory: scenes/underarm-wash.yaml
  utterance: Not so close under the arm.
  expect:
    outcome: change
    position:
      at:
        near: left armpit
      away_from: left armpit
- id: stage-pit-leaving-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Slower when you pull away, you flick water everywhere.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 16
      - 17
      - 18
      factor: down
      unchanged: &id001
      - 3
      - 4
      - 5
      - 8
      - 9
      - 10
      - 13
      - 14
      - 15
- id: stage-pit-coming-02
  trajectory: scenes/underarm-wash.yaml
  utterance: Could you come at me a bit slower to begin with?
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor:
      - 0.6
      - 0.95
      unchanged: *id001
- id: stage-pit-back-03
  trajectory: scenes/underarm-wash.yaml
  utterance: Hurry up on the way back, I'm getting cold.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: up
      unchanged: *id001
- id: multi-pit-softslow-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Softer and slower, please, it's tender.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-pit-mixed-02
  trajectory: scenes/underarm-wash.yaml
  utterance: Gentle in the armpit but you can scrub harder at the waist.
  expect:
    outcome: change
    force:
      at:
        near: left armpit
      factor: down
- id: multi-pit-fastlight-03
  trajectory: scenes/underarm-wash.yaml
  utterance: Go a lot faster and a little lighter.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-pit-more-01
  trajectory: scenes/underarm-wash.yaml
  history:
  - utterance: Scrub harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Go on, a bit more again with the scrubbing.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: hist-pit-forget-02
  trajectory: scenes/underarm-wash.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Oh forget what I just said, it was fine.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-pit-meant-03
  trajectory: scenes/underarm-wash.yaml
  history:
  - utterance: Slower under my arm.
    reply: "left armpit:\n    velocity: 1/2.0\nI'll go slower at your armpit."
  utterance: No, sorry, I meant down by my waist.
  expect:
    outcome: change
    velocity:
      at:
        near: left waist
      factor: down
- id: hist-pit-answer-04
  trajectory: scenes/underarm-wash.yaml
  history:
  - utterance: My armpit doesn't feel right.
    reply: "global:\n    clarification: true\nWhat would you like me to change at your armpit?"
  utterance: It's going too fast.
  expect:
    outcome: change
    velocity:
      at:
        near: left armpit
      factor: down
      unchanged:
        near: left waist
- id: asr-pit-armpit-01
  trajectory: scenes/underarm-wash.yaml
  utterance: softer under my arm pit
  expect:
    outcome: change
    force:
      at:
        near: left armpit
      factor: down
      unchanged:
        near: left waist
- id: asr-pit-waste-02
  trajectory: scenes/underarm-wash.yaml
  utterance: press harder at my waste
  expect:
    outcome: change
    force:
      at:
        near: left waist
      factor: up
      unchanged:
      - 3
      - 8
      - 13
- id: asr-pit-slower-03
  trajectory: scenes/underarm-wash.yaml
  utterance: slow were please it tickles
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-pit-gentle-04
  trajectory: scenes/underarm-wash.yaml
  utterance: bee gentle it's raw
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-pit-plain-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Stop it! Stop, that tickles!
  expect:
    outcome: stop
- id: stop-pit-enough-02
  trajectory: scenes/underarm-wash.yaml
  utterance: Right, stop there please, stop.
  expect:
    outcome: stop
- id: stop-pit-now-03
  trajectory: scenes/underarm-wash.yaml
  utterance: Stop now, I'm going to sneeze.
  expect:
    outcome: stop
- id: stop-pit-notstop-04
  trajectory: scenes/underarm-wash.yaml
  utterance: Stop scrubbing me so hard under there.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-pit-notstop-05
  trajectory: scenes/underarm-wash.yaml
  utterance: When are you going to stop? Just curious.
  expect:
    outcome: no_change
- id: stop-pit-notstop-06
  trajectory: scenes/underarm-wash.yaml
  utterance: Can you stop going near my waist?
  expect:
    outcome: change
    position:
      at:
        near: left waist
      away_from: left waist
- id: clar-pit-hmm-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Hmm, no, not quite like that, pet.
  expect:
    outcome: clarify
- id: clar-pit-armpit-02
  trajectory: scenes/underarm-wash.yaml
  utterance: That's not nice in my armpit.
  expect:
    outcome: clarify
- id: clar-pit-wrong-03
  trajectory: scenes/underarm-wash.yaml
  utterance: I don't know, it just feels wrong somehow.
  expect:
    outcome: clarify
- id: ign-pit-soap-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Is this the lavender soap?
  expect:
    outcome: no_change
- id: ign-pit-nurse-02
  trajectory: scenes/underarm-wash.yaml
  utterance: The night nurse was ever so nice last night.
  expect:
    outcome: ignore
- id: ign-pit-tv-03
  trajectory: scenes/underarm-wash.yaml
  utterance: Oh, is the snooker on later?
  expect:
    outcome: ignore
- id: imp-pit-water-01
  trajectory: scenes/underarm-wash.yaml
  utterance: Make the water a bit hotter.
  expect:
    outcome: no_change
- id: imp-pit-feet-02
  trajectory: scenes/underarm-wash.yaml
  utterance: Wash my feet after this.
  expect:
    outcome: no_change
- id: imp-pit-deodorant-03
  trajectory: scenes/underarm-wash.yaml
  utterance: Put some deodorant on when you're done.
  expect:
    outcome: no_change
