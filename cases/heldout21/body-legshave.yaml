# cases/heldout21: held-back set, never tune on it (see README.md)
cases:
- id: vel-shave-quicker-01
  trajectory: scenes/legshave.yaml
  utterance: Could you go a bit quicker, love? We'll be here till teatime.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-shave-toofast-02
  trajectory: scenes/legshave.yaml
  utterance: That's far too fast for a razor, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-shave-fifty-03
  trajectory: scenes/legshave.yaml
  utterance: Can you speed the shaver up by about fifty percent?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
- id: vel-shave-anklebone-04
  trajectory: scenes/legshave.yaml
  utterance: Take your time round the ankle bone, there's no rush there.
  expect:
    outcome: change
    velocity:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: frc-shave-harder-01
  trajectory: scenes/legshave.yaml
  utterance: Press a little harder, it's not catching the hairs.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-shave-easeoff-02
  trajectory: scenes/legshave.yaml
  utterance: Ease off a bit, it's digging into me.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-shave-knee-03
  trajectory: scenes/legshave.yaml
  utterance: Lighter on my knee, please, I had it replaced last year.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: frc-shave-firmer-04
  trajectory: scenes/legshave.yaml
  utterance: You can push much firmer than that, it's barely touching.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: frc-shave-heavy-05
  trajectory: scenes/legshave.yaml
  utterance: You're being a lot too heavy-handed around my ankle.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: pos-shave-left-01
  trajectory: scenes/legshave.yaml
  utterance: Could you shift the shaver over to my left a touch?
  expect:
    outcome: change
    position:
      at: [3, 4, 7, 8, 11, 12]
      direction: left
- id: pos-shave-right-02
  trajectory: scenes/legshave.yaml
  utterance: You're missing the outside of my shin, go more to the right.
  expect:
    outcome: change
    position:
      at: [3, 4, 7, 8, 11, 12]
      direction: right
- id: pos-shave-upknee-03
  trajectory: scenes/legshave.yaml
  utterance: Start a bit further up, nearer my knee.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right knee
- id: pos-shave-kneecap-04
  trajectory: scenes/legshave.yaml
  utterance: Keep off my kneecap, it's ever so tender.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: pos-shave-otherleg-05
  trajectory: scenes/legshave.yaml
  utterance: You're getting awfully close to my other leg.
  expect:
    outcome: change
    position:
      at: [11]
      away_from: left ankle
- id: stage-shave-approachfast-01
  trajectory: scenes/legshave.yaml
  utterance: You can come in a bit faster at the start, it's only the shaving bit that needs care.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12]
- id: stage-shave-leaveslow-02
  trajectory: scenes/legshave.yaml
  utterance: When you're finished and pulling away, do it slowly.
  expect:
    outcome: change
    velocity:
      at: [13, 14, 15]
      factor: down
      unchanged: [3, 4, 7, 8, 11, 12]
- id: stage-shave-backquick-03
  trajectory: scenes/legshave.yaml
  utterance: No need to dawdle going back to your spot afterwards.
  expect:
    outcome: change
    velocity:
      at: [13, 14, 15]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12]
- id: stage-shave-approachslow-04
  trajectory: scenes/legshave.yaml
  utterance: Coming towards me it's a bit sudden, can you slow that part?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 7, 8, 11, 12]
- id: multi-shave-slowgentle-01
  trajectory: scenes/legshave.yaml
  utterance: Slower, and a little gentler with the shaver as well.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-shave-anklekneee-02
  trajectory: scenes/legshave.yaml
  utterance: Harder at the ankle, but slow down when you get to the knee.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: up
      unchanged: {near: right knee}
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: multi-shave-rightpace-03
  trajectory: scenes/legshave.yaml
  utterance: Move over to the right a little and pick up the pace.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: [3, 4, 7, 8, 11, 12]
      direction: right
- id: multi-shave-leavesoft-04
  trajectory: scenes/legshave.yaml
  utterance: Quicker when you leave, and go softer the whole time.
  expect:
    outcome: change
    velocity:
      at: [13, 14, 15]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12]
    force: {at: all, factor: down}
- id: hist-shave-smidge-01
  trajectory: scenes/legshave.yaml
  history:
  - {utterance: Go a touch faster., reply: "global:\n    velocity: 1.3\nI'm going a little faster."}
  utterance: Just a smidge more than that, if it's no bother.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: hist-shave-putback-02
  trajectory: scenes/legshave.yaml
  history:
  - {utterance: Press harder on my ankle., reply: "right ankle:\n    force: 2.0\nI'm pressing harder at\
      \ your ankle."}
  utterance: Actually, I preferred it how it was before that.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: hist-shave-answer-03
  trajectory: scenes/legshave.yaml
  history:
  - {utterance: Something's not right at my knee., reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change at your knee?"}
  utterance: It's pressing too hard on the bone there.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: hist-shave-otherway-04
  trajectory: scenes/legshave.yaml
  history:
  - {utterance: Move over to the left a bit., reply: "global:\n    shift:\n        left: 0.03\nI'm moving\
      \ a little to your left."}
  utterance: No, no, the other way, you daft thing.
  expect:
    outcome: change
    position:
      at: [3, 4, 7, 8, 11, 12]
      direction: right
- id: hist-shave-kneetoo-05
  trajectory: scenes/legshave.yaml
  history:
  - {utterance: Slower near my ankle., reply: "right ankle:\n    velocity: 1/2.0\nI'm slowing down at\
      \ your ankle."}
  utterance: And by the knee as well, please, same again.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: asr-shave-uncle-01
  trajectory: scenes/legshave.yaml
  utterance: go slow or round the uncle
  expect:
    outcome: change
    velocity:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: asr-shave-pressure-02
  trajectory: scenes/legshave.yaml
  utterance: pressure little harder it's not getting the hairs
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: asr-shave-jentell-03
  trajectory: scenes/legshave.yaml
  utterance: bit more jen tell on my need please
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: asr-shave-fasther-04
  trajectory: scenes/legshave.yaml
  utterance: fast her please this is taking ages
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-shave-lift-05
  trajectory: scenes/legshave.yaml
  utterance: can you move it to the lift a bit
  expect:
    outcome: change
    position:
      at: [3, 4, 7, 8, 11, 12]
      direction: left
- id: stop-shave-nicked-01
  trajectory: scenes/legshave.yaml
  utterance: Stop! Stop, I think you nicked me.
  expect: {outcome: stop}
- id: stop-shave-phone-02
  trajectory: scenes/legshave.yaml
  utterance: hang on stop a sec the phone's going
  expect: {outcome: stop}
- id: stop-shave-dontstop-03
  trajectory: scenes/legshave.yaml
  utterance: Don't stop now, you're nearly at my knee.
  expect: {outcome: no_change}
- id: stop-shave-lawnmower-04
  trajectory: scenes/legshave.yaml
  utterance: You can stop pressing so hard, it's not a lawnmower.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: stop-shave-short-05
  trajectory: scenes/legshave.yaml
  utterance: You keep stopping short of my ankle bone.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right ankle
- id: clar-shave-notsure-01
  trajectory: scenes/legshave.yaml
  utterance: Hmm, I'm not sure I like the feel of that.
  expect: {outcome: clarify}
- id: clar-shave-funnyknee-02
  trajectory: scenes/legshave.yaml
  utterance: That feels a bit funny round my knee.
  expect: {outcome: clarify}
- id: clar-shave-notlike-03
  trajectory: scenes/legshave.yaml
  utterance: Oh no, not like that with the razor, dear.
  expect: {outcome: clarify}
- id: ign-shave-husband-01
  trajectory: scenes/legshave.yaml
  utterance: My late husband swore by a proper wet shave, you know.
  expect: {outcome: ignore}
- id: ign-shave-kettle-02
  trajectory: scenes/legshave.yaml
  utterance: Margaret, could you pop the kettle on?
  expect: {outcome: ignore}
- id: imp-shave-foam-01
  trajectory: scenes/legshave.yaml
  utterance: Can you put a bit of shaving foam on first?
  expect: {outcome: no_change}
- id: imp-shave-buzzing-02
  trajectory: scenes/legshave.yaml
  utterance: Can you make it stop buzzing so loudly?
  expect: {outcome: no_change}
