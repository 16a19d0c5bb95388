# cases/heldout28: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-pet-01
  trajectory: feeding
  utterance: Too quick, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-feed-twice-02
  trajectory: feeding
  utterance: You can go twice the speed, I'm not going to choke.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-feed-sloweater-03
  trajectory: feeding
  utterance: Dad's a slow eater, he'll need you much slower than this.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: Don't press the spoon so hard against her lips.
  expect:
    outcome: change
    force:
      at: &id002
        near: mouth
      factor: down
      unchanged: &id001
        near: bowl
- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: You're barely getting anything on the spoon, scoop a bit firmer in the bowl.
  expect:
    outcome: change
    force:
      at: *id001
      factor: up
      unchanged: *id002
- id: frc-feed-overall-03
  trajectory: feeding
  utterance: Less pressure overall, please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-feed-reach-01
  trajectory: feeding
  utterance: Closer... I can't reach.
  expect:
    outcome: change
    position:
      at: *id002
      toward: mouth
- id: pos-feed-leanin-02
  trajectory: feeding
  utterance: Keep the spoon a bit further from my mouth, I'll lean in.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: mouth
- id: pos-feed-bowl-03
  trajectory: feeding
  utterance: It's not getting down into the bowl properly.
  expect:
    outcome: change
    position:
      at: *id001
      toward: bowl
- id: stage-feed-upslow-01
  trajectory: feeding
  utterance: Can you bring it up to his mouth more slowly? He gets nervous.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
      unchanged:
      - 3
      - 4
      - 8
      - 15
      - 22
- id: stage-feed-dawdle-02
  trajectory: feeding
  utterance: No need to dawdle on the way back to the bowl.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      - 22
      factor: up
      unchanged:
      - 6
      - 13
      - 20
      - 7
      - 14
- id: multi-feed-gentler-01
  trajectory: feeding
  utterance: Slower and gentler with her, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-feed-quicksoft-02
  trajectory: feeding
  utterance: Quicker overall, and softer against my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: multi-feed-closerslow-03
  trajectory: feeding
  utterance: Bit closer to my mouth, and do go a touch slower.
  expect:
    outcome: change
    position:
      at: *id002
      toward: mouth
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-feed-still-01
  trajectory: feeding
  history:
  - utterance: Slower.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: Slower still, pet, I'm not in a rush.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-feed-scrap-02
  trajectory: feeding
  history:
  - utterance: Come closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: Scrap that, put it back.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: mouth
- id: hist-feed-answer-03
  trajectory: feeding
  history:
  - utterance: He's not happy with that.
    reply: "global:\n    clarification: true\nWhat would he like me to change?"
  utterance: It's the speed, it's too fast for him.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-feed-easeoff-04
  trajectory: feeding
  history:
  - utterance: Press harder in the bowl.
    reply: "bowl:\n    force: 2.0\nI'm pressing harder in the bowl."
  utterance: Ease off that a little.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: come in closer to my mouse with it
  expect:
    outcome: change
    position:
      at: *id002
      toward: mouth
- id: asr-feed-slowwhere-02
  trajectory: feeding
  utterance: slow where in the bowl
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: down
      unchanged: *id002
- id: asr-feed-pressyour-03
  trajectory: feeding
  utterance: less press your at my mouth
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: stop-feed-enough-01
  trajectory: feeding
  utterance: Stop, I've had enough now, thank you.
  expect:
    outcome: stop
- id: stop-feed-asr-02
  trajectory: feeding
  utterance: stop stop
  expect:
    outcome: stop
- id: stop-feed-nothover-03
  trajectory: feeding
  utterance: Stop hovering so close to my face.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: mouth
- id: stop-feed-notpie-04
  trajectory: feeding
  utterance: I could never stop eating my wife's shepherd's pie.
  expect:
    outcome: ignore
- id: clar-feed-notworking-01
  trajectory: feeding
  utterance: That's not working for her.
  expect:
    outcome: clarify
- id: clar-feed-mouth-02
  trajectory: feeding
  utterance: Something's off at my mouth.
  expect:
    outcome: clarify
- id: ign-feed-legion-01
  trajectory: feeding
  utterance: This soup's not a patch on the one they did at the Legion.
  expect:
    outcome: ignore
- id: imp-feed-bread-01
  trajectory: feeding
  utterance: Could you cut his bread up into little pieces?
  expect:
    outcome: no_change
