# cases/heldout52: held-back set, never tune on it (see README.md)
cases:
- id: vel-shin-raw-01
  trajectory: scenes/shin-dressing.yaml
  utterance: Slow down a little, would you, it's still quite raw.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-shin-glass-02
  trajectory: scenes/shin-dressing.yaml
  utterance: You can speed up, I'm not made of glass.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-shin-cold-03
  trajectory: scenes/shin-dressing.yaml
  utterance: Much quicker, please, my leg's getting cold.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-shin-knee-04
  trajectory: scenes/shin-dressing.yaml
  utterance: Take it slower round the knee, it's stiff.
  expect:
    outcome: change
    velocity:
      at: {near: left knee}
      factor: down
      unchanged: {near: left ankle}
- id: vel-shin-third-05
  trajectory: scenes/shin-dressing.yaml
  utterance: Take about a third off your speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.72]
- id: frc-shin-sore-01
  trajectory: scenes/shin-dressing.yaml
  utterance: Gentler, it's really sore today.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-shin-stick-02
  trajectory: scenes/shin-dressing.yaml
  utterance: You can press it down a bit firmer so it sticks properly.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-shin-ankle-03
  trajectory: scenes/shin-dressing.yaml
  utterance: Ease right off around my ankle.
  expect:
    outcome: change
    force:
      at: {near: left ankle}
      factor: down
      unchanged: {near: left knee}
- id: frc-shin-middle-04
  trajectory: scenes/shin-dressing.yaml
  utterance: Push harder down the middle of my shin.
  expect:
    outcome: change
    force:
      at: {near: left shin}
      factor: up
- id: frc-shin-half-05
  trajectory: scenes/shin-dressing.yaml
  utterance: Use half the pressure you're using now.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-shin-kneeaway-01
  trajectory: scenes/shin-dressing.yaml
  utterance: You're a bit close to my knee, it's tender just there.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      away_from: left knee
- id: pos-shin-anklebone-02
  trajectory: scenes/shin-dressing.yaml
  utterance: Keep further off my ankle bone.
  expect:
    outcome: change
    position:
      at: {near: left ankle}
      away_from: left ankle
- id: pos-shin-upshin-03
  trajectory: scenes/shin-dressing.yaml
  utterance: Can you go a bit further up my shin?
  expect:
    outcome: change
    position:
      at: {near: left shin}
      toward: left knee
- id: pos-shin-downankle-04
  trajectory: scenes/shin-dressing.yaml
  utterance: Bring it further down towards my ankle.
  expect:
    outcome: change
    position:
      at: {near: left shin}
      toward: left ankle
- id: pos-shin-kneeend-05
  trajectory: scenes/shin-dressing.yaml
  utterance: Get in closer to the knee end, the dressing's not reaching.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      toward: left knee
- id: pos-shin-byknee-06
  trajectory: scenes/shin-dressing.yaml
  utterance: When you're up by my knee, come a bit lower down my leg.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      toward: left shin
- id: stage-shin-comein-01
  trajectory: scenes/shin-dressing.yaml
  utterance: Could you come in more slowly? It makes me jumpy.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: stage-shin-whizz-02
  trajectory: scenes/shin-dressing.yaml
  utterance: You can whizz off a bit quicker once you're done.
  expect:
    outcome: change
    velocity:
      at: [14, 15]
      factor: [1.05, 1.6]
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: stage-shin-liftaway-03
  trajectory: scenes/shin-dressing.yaml
  utterance: Slower as you lift away from my leg, please.
  expect:
    outcome: change
    velocity:
      at: [14, 15]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: multi-shin-slowlight-01
  trajectory: scenes/shin-dressing.yaml
  utterance: Slower, and a lot lighter with it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.33, 0.56]
- id: multi-shin-kneeout-02
  trajectory: scenes/shin-dressing.yaml
  utterance: Softer at my knee and quicker on the way out.
  expect:
    outcome: change
    force:
      at: {near: left knee}
      factor: down
      unchanged: {near: left ankle}
    velocity:
      at: [14, 15]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: multi-shin-ankleeasy-03
  trajectory: scenes/shin-dressing.yaml
  utterance: Stay a bit further from my ankle, and go gentler all over.
  expect:
    outcome: change
    position:
      at: {near: left ankle}
      away_from: left ankle
    force: {at: all, factor: down}
- id: hist-shin-evenslower-01
  trajectory: scenes/shin-dressing.yaml
  history:
  - {utterance: Go slower., reply: "global:\n    velocity: 1/2.0\nI'm slowing down."}
  utterance: Slower still, I'd say.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-shin-backto-02
  trajectory: scenes/shin-dressing.yaml
  history:
  - {utterance: Press a bit harder., reply: "global:\n    force: 1.5\nI'm pressing a bit harder."}
  utterance: Actually that's too much, go back to how it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.55, 0.8]
- id: hist-shin-meantknee-03
  trajectory: scenes/shin-dressing.yaml
  history:
  - {utterance: Gentler round my ankle., reply: "left ankle:\n    force: 1/2.0\nI'll be gentler at your ankle."}
  utterance: Sorry, not the ankle, it's my knee I meant.
  expect:
    outcome: change
    force:
      at: {near: left knee}
      factor: down
- id: hist-shin-answer-04
  trajectory: scenes/shin-dressing.yaml
  history:
  - {utterance: 'Ooh, that''s not nice.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: You're going at it far too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: hist-shin-otherway-05
  trajectory: scenes/shin-dressing.yaml
  history:
  - {utterance: Closer to my ankle., reply: "left ankle:\n    attract: 2.0\nI'm moving closer to your ankle."}
  utterance: Other way, love, you've got it backwards.
  expect:
    outcome: change
    position:
      at: {near: left ankle}
      away_from: left ankle
- id: asr-shin-chin-01
  trajectory: scenes/shin-dressing.yaml
  utterance: jen tler on my chin please
  expect:
    outcome: change
    force:
      at: {near: left shin}
      factor: down
- id: asr-shin-uncle-02
  trajectory: scenes/shin-dressing.yaml
  utterance: slower near my uncle
  expect:
    outcome: change
    velocity:
      at: {near: left ankle}
      factor: down
      unchanged: {near: left knee}
- id: asr-shin-hardher-03
  trajectory: scenes/shin-dressing.yaml
  utterance: press hard her it's not sticking
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-shin-quickher-04
  trajectory: scenes/shin-dressing.yaml
  utterance: could you go quick her when you leave
  expect:
    outcome: change
    velocity:
      at: [14, 15]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: asr-shin-need-05
  trajectory: scenes/shin-dressing.yaml
  utterance: not so close to my need it's sore
  expect:
    outcome: change
    position:
      at: {near: left knee}
      away_from: left knee
- id: stop-shin-catching-01
  trajectory: scenes/shin-dressing.yaml
  utterance: Stop, stop, it's catching on the wound!
  expect: {outcome: stop}
- id: stop-shin-thatlldo-02
  trajectory: scenes/shin-dressing.yaml
  utterance: Right, please stop now, that'll do.
  expect: {outcome: stop}
- id: stop-shin-sneeze-03
  trajectory: scenes/shin-dressing.yaml
  utterance: Can you stop a sec? I think I'm going to sneeze.
  expect: {outcome: stop}
- id: stop-shin-rushing-04
  trajectory: scenes/shin-dressing.yaml
  utterance: Stop rushing over the sore bit.
  expect:
    outcome: change
    velocity:
      at: {near: left shin}
      factor: down
- id: clar-shin-notsure-01
  trajectory: scenes/shin-dressing.yaml
  utterance: Mm, can't say I'm keen on that.
  expect: {outcome: clarify}
- id: clar-shin-knee-02
  trajectory: scenes/shin-dressing.yaml
  utterance: Something's not right with my knee there.
  expect: {outcome: clarify}
- id: clar-shin-funny-03
  trajectory: scenes/shin-dressing.yaml
  utterance: That's a funny old feeling.
  expect: {outcome: clarify}
- id: ign-shin-match-01
  trajectory: scenes/shin-dressing.yaml
  utterance: Did you see the cricket score this morning?
  expect: {outcome: no_change}
- id: ign-shin-cake-02
  trajectory: scenes/shin-dressing.yaml
  utterance: My daughter's bringing a cake round later.
  expect: {outcome: ignore}
- id: ign-shin-healing-03
  trajectory: scenes/shin-dressing.yaml
  utterance: The nurse reckons it's healing nicely.
  expect: {outcome: ignore}
- id: imp-shin-rightfoot-01
  trajectory: scenes/shin-dressing.yaml
  utterance: Could you do my right foot after this?
  expect: {outcome: no_change}
- id: imp-shin-cooler-02
  trajectory: scenes/shin-dressing.yaml
  utterance: Can you make the dressing a bit cooler?
  expect: {outcome: no_change}
