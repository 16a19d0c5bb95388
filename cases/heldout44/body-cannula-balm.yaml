# cases/heldout44: held-back set, never tune on it (see README.md)
cases:
- id: vel-cann-nervous-01
  trajectory: scenes/cannula-balm.yaml
  utterance: Ooh, could you slow right down? It makes me nervous.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-cann-allday-02
  trajectory: scenes/cannula-balm.yaml
  utterance: Go a touch quicker, we'll be here all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: vel-cann-nose-03
  trajectory: scenes/cannula-balm.yaml
  utterance: Take it slower round my nose.
  expect:
    outcome: change
    velocity:
      at:
        near: nose
      factor: down
      unchanged: [1, 14]
- id: vel-cann-ears-04
  trajectory: scenes/cannula-balm.yaml
  utterance: Go much slower over my ears.
  expect:
    outcome: change
    velocity:
      at:
        near: left ear
      factor: down
      unchanged: [1, 14]
- id: vel-cann-used-05
  trajectory: scenes/cannula-balm.yaml
  utterance: You can speed up a fair bit, I'm used to this by now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: frc-cann-nosehard-01
  trajectory: scenes/cannula-balm.yaml
  utterance: That's pressing a bit hard on my nose.
  expect:
    outcome: change
    force:
      at:
        near: nose
      factor: down
- id: frc-cann-earsfirm-02
  trajectory: scenes/cannula-balm.yaml
  utterance: You can press a little firmer on my ears, it's not going on.
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: [1.05, 1.8]
- id: frc-cann-paper-03
  trajectory: scenes/cannula-balm.yaml
  utterance: Lighter please, my skin's like paper these days.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-cann-raw-04
  trajectory: scenes/cannula-balm.yaml
  utterance: Barely touch my nose, it's red raw.
  expect:
    outcome: change
    force:
      at:
        near: nose
      factor: down
- id: frc-cann-overall-05
  trajectory: scenes/cannula-balm.yaml
  utterance: Put a bit more pressure on overall.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: pos-cann-nose-01
  trajectory: scenes/cannula-balm.yaml
  utterance: Come in a little closer to my nose, you're hardly reaching it.
  expect:
    outcome: change
    position:
      at:
        near: nose
      toward: nose
- id: pos-cann-eyes-02
  trajectory: scenes/cannula-balm.yaml
  utterance: Keep well back from my eyes.
  expect:
    outcome: change
    position:
      at:
        near: nose
      away_from: left eye
- id: pos-cann-lip-03
  trajectory: scenes/cannula-balm.yaml
  utterance: A bit lower, more onto my top lip.
  expect:
    outcome: change
    position:
      at:
        near: nose
      toward: mouth
- id: pos-cann-eartop-04
  trajectory: scenes/cannula-balm.yaml
  utterance: Get closer in to my ears, you're missing where the tube sits.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      toward: left ear
- id: pos-cann-mouth-05
  trajectory: scenes/cannula-balm.yaml
  utterance: Mind my mouth, you're getting balm on my lips.
  expect:
    outcome: change
    position:
      at:
        near: nose
      away_from: mouth
- id: pos-cann-rightear-06
  trajectory: scenes/cannula-balm.yaml
  utterance: Keep a bit further off my right ear, you're catching the tube.
  expect:
    outcome: change
    position:
      at:
        near: right ear
      away_from: right ear
- id: stage-cann-jumpy-01
  trajectory: scenes/cannula-balm.yaml
  utterance: Come toward my face a lot slower, it makes me jumpy.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 7, 8, 11, 12]
- id: stage-cann-whizz-02
  trajectory: scenes/cannula-balm.yaml
  utterance: Once you've finished you can whizz away a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [14]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12]
- id: stage-cann-comingin-03
  trajectory: scenes/cannula-balm.yaml
  utterance: Ease up on the speed as you're coming in.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 7, 8, 11, 12]
- id: multi-cann-nose-01
  trajectory: scenes/cannula-balm.yaml
  utterance: Lighter and slower on my nose.
  expect:
    outcome: change
    velocity:
      at:
        near: nose
      factor: down
      unchanged: [1, 14]
    force:
      at:
        near: nose
      factor: down
- id: multi-cann-quickmouth-02
  trajectory: scenes/cannula-balm.yaml
  utterance: A bit quicker overall, and not so close to my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
    position:
      at:
        near: nose
      away_from: mouth
- id: multi-cann-earsnose-03
  trajectory: scenes/cannula-balm.yaml
  utterance: Press firmer on my ears but go slower under my nose.
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: up
    velocity:
      at:
        near: nose
      factor: down
      unchanged: [1, 14]
- id: hist-cann-evenslower-01
  trajectory: scenes/cannula-balm.yaml
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
  utterance: Slower still, if you can manage it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-cann-undo-02
  trajectory: scenes/cannula-balm.yaml
  history:
  - utterance: Closer to my nose.
    reply: "nose:\n    attract: 2.0\nI'm moving closer to your nose."
  utterance: No, undo that, it tickles.
  expect:
    outcome: change
    position:
      at:
        near: nose
      away_from: nose
- id: hist-cann-answer-03
  trajectory: scenes/cannula-balm.yaml
  history:
  - utterance: That's not nice.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's pressing too hard on my ears.
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: down
- id: hist-cann-touchslower-04
  trajectory: scenes/cannula-balm.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Hmm, a touch slower than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: hist-cann-same-05
  trajectory: scenes/cannula-balm.yaml
  history:
  - utterance: Be gentler on my left ear.
    reply: "left ear:\n    force: 1/2.0\nI'll be gentler on your left ear."
  utterance: Do the same on the right one.
  expect:
    outcome: change
    force:
      at:
        near: right ear
      factor: down
- id: asr-cann-knows-01
  trajectory: scenes/cannula-balm.yaml
  utterance: Slow down near my knows.
  expect:
    outcome: change
    velocity:
      at:
        near: nose
      factor: down
      unchanged: [1, 14]
- id: asr-cann-gentleor-02
  trajectory: scenes/cannula-balm.yaml
  utterance: Gentle or round my nose please.
  expect:
    outcome: change
    force:
      at:
        near: nose
      factor: down
- id: asr-cann-eyes-03
  trajectory: scenes/cannula-balm.yaml
  utterance: Move away from my eyes its to close.
  expect:
    outcome: change
    position:
      at:
        near: nose
      away_from: left eye
- id: asr-cann-fastor-04
  trajectory: scenes/cannula-balm.yaml
  utterance: Can you go fast or with it please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-cann-year-05
  trajectory: scenes/cannula-balm.yaml
  utterance: Can you lighten up on the left year.
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: down
- id: stop-cann-eye-01
  trajectory: scenes/cannula-balm.yaml
  utterance: Stop, stop, you're going in my eye!
  expect:
    outcome: stop
- id: stop-cann-sneeze-02
  trajectory: scenes/cannula-balm.yaml
  utterance: Please stop a sec, I think I'm going to sneeze.
  expect:
    outcome: stop
- id: stop-cann-enough-03
  trajectory: scenes/cannula-balm.yaml
  utterance: Okay, that's enough now, stop.
  expect:
    outcome: stop
- id: stop-cann-jabbing-04
  trajectory: scenes/cannula-balm.yaml
  utterance: Stop jabbing at my nose like that, softer.
  expect:
    outcome: change
    force:
      at:
        near: nose
      factor: down
- id: clar-cann-horrible-01
  trajectory: scenes/cannula-balm.yaml
  utterance: Ugh, that's horrible.
  expect:
    outcome: clarify
- id: clar-cann-off-02
  trajectory: scenes/cannula-balm.yaml
  utterance: Something's a bit off there.
  expect:
    outcome: clarify
- id: clar-cann-rightear-03
  trajectory: scenes/cannula-balm.yaml
  utterance: It's weird on my right ear.
  expect:
    outcome: clarify
- id: ign-cann-twoyears-01
  trajectory: scenes/cannula-balm.yaml
  utterance: I've been on this oxygen nearly two years now.
  expect:
    outcome: ignore
- id: ign-cann-football-02
  trajectory: scenes/cannula-balm.yaml
  utterance: Did you see the match on Saturday?
  expect:
    outcome: no_change
- id: ign-cann-cool-03
  trajectory: scenes/cannula-balm.yaml
  utterance: Mm, the balm's nice and cool.
  expect:
    outcome: ignore
- id: imp-cann-forehead-01
  trajectory: scenes/cannula-balm.yaml
  utterance: Do my forehead too while you're there.
  expect:
    outcome: no_change
- id: imp-cann-oxygen-02
  trajectory: scenes/cannula-balm.yaml
  utterance: Could you turn my oxygen up a bit?
  expect:
    outcome: no_change
