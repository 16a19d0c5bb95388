# cases/heldout19: held-back set, never tune on it (see README.md)
cases:
- id: vel-trs-wobbly-01
  trajectory: scenes/b-trousers.yaml
  utterance: Oh, not so quick, love, I'm a bit wobbly on my feet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-trs-goodhold-02
  trajectory: scenes/b-trousers.yaml
  utterance: You can get a move on now, I've got a good hold of the rail.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-trs-percent-03
  trajectory: scenes/b-trousers.yaml
  utterance: Could you go about thirty percent faster than that?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.25
      - 1.36
- id: vel-trs-badknee-04
  trajectory: scenes/b-trousers.yaml
  utterance: Take it slower going over my knee, it's the bad one.
  expect:
    outcome: change
    velocity:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: frc-trs-dragging-01
  trajectory: scenes/b-trousers.yaml
  utterance: You're dragging the material against my skin quite hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-trs-slipping-02
  trajectory: scenes/b-trousers.yaml
  utterance: Grip a little firmer, they keep slipping back down.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-trs-newhip-03
  trajectory: scenes/b-trousers.yaml
  utterance: Ease off the pressure round my hip, I had it replaced last spring.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
      unchanged:
        near: right knee
- id: frc-trs-bruises-04
  trajectory: scenes/b-trousers.yaml
  utterance: Mind her ankle, she bruises like a peach, go softer there.
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: pos-trs-kneecap-01
  trajectory: scenes/b-trousers.yaml
  utterance: Don't rub so close to my kneecap, it's tender.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      away_from: right knee
- id: pos-trs-further-up-02
  trajectory: scenes/b-trousers.yaml
  utterance: Further up my leg, please, you've left them bunched at the knee.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      toward: right hip
- id: pos-trs-insideleg-03
  trajectory: scenes/b-trousers.yaml
  utterance: Move over to my right a touch, you're rubbing the inside of my leg.
  expect:
    outcome: change
    position:
      at: &id001
      - 3
      - 4
      - 6
      - 7
      direction: right
- id: pos-trs-flapping-04
  trajectory: scenes/b-trousers.yaml
  utterance: Keep in a bit closer to the leg, the fabric's flapping about.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      toward: right knee
- id: pos-trs-round-back-05
  trajectory: scenes/b-trousers.yaml
  utterance: You're too far round the back of my leg, come further forward.
  expect:
    outcome: change
    position:
      at: *id001
      direction: forward
- id: stage-trs-jumpy-01
  trajectory: scenes/b-trousers.yaml
  utterance: When you're coming down to my foot, go a little slower, it makes me jumpy.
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
- id: stage-trs-whizz-02
  trajectory: scenes/b-trousers.yaml
  utterance: Once you've let go at the top you can whizz back out of the way.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      factor: up
      unchanged: *id001
- id: stage-trs-startles-03
  trajectory: scenes/b-trousers.yaml
  utterance: Slow right down on your way in to her, she startles easily.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: stage-trs-swinging-04
  trajectory: scenes/b-trousers.yaml
  utterance: Going away afterwards, slower please, I don't like it swinging past me.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      factor: down
      unchanged: *id001
- id: multi-trs-slowgentle-01
  trajectory: scenes/b-trousers.yaml
  utterance: Slower, and be a tad gentler with the pulling too.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-trs-quickknee-02
  trajectory: scenes/b-trousers.yaml
  utterance: Go a bit quicker overall, but press softer when you get to the knee.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right hip
- id: multi-trs-anklegrip-03
  trajectory: scenes/b-trousers.yaml
  utterance: Come in closer at the ankle and don't press so hard there.
  expect:
    outcome: change
    position:
      at:
        near: right ankle
      toward: right ankle
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right hip
- id: multi-trs-twiceout-04
  trajectory: scenes/b-trousers.yaml
  utterance: Twice as fast on the way out, and half the pressure all the way up.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      factor:
      - 1.9
      - 2.1
      unchanged: *id001
    force:
      at: all
      factor:
      - 0.48
      - 0.52
- id: hist-trs-bitmore-01
  trajectory: scenes/b-trousers.yaml
  history:
  - utterance: Could you slow down a bit?
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Bit more than that, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.5
      - 0.95
- id: hist-trs-putback-02
  trajectory: scenes/b-trousers.yaml
  history:
  - utterance: Press harder at my knee, it won't go over.
    reply: "right knee:\n    force: 2.0\nI'm pressing harder at your knee."
  utterance: No, put that back how it was, it hurt.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor:
      - 0.4
      - 0.8
      unchanged:
        near: right hip
- id: hist-trs-answer-03
  trajectory: scenes/b-trousers.yaml
  history:
  - utterance: That's not right at all.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: The pulling, it's far too strong.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-trs-meantknee-04
  trajectory: scenes/b-trousers.yaml
  history:
  - utterance: Softer at my ankle.
    reply: "right ankle:\n    force: 1/2.0\nI'll be gentler at your ankle."
  utterance: Sorry, I meant the knee, not the ankle.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right hip
- id: hist-trs-otherway-05
  trajectory: scenes/b-trousers.yaml
  history:
  - utterance: Move a bit to my left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
  utterance: Oops, wrong way, go the other way.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: hist-trs-notthatmuch-06
  trajectory: scenes/b-trousers.yaml
  history:
  - utterance: Speed up when you head back.
    reply: "waypoint 8:\n    velocity: 2.0\nwaypoint 9:\n    velocity: 2.0\nI'll move away faster."
  utterance: Ooh, not quite that much, dear.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      factor:
      - 0.5
      - 0.95
      unchanged: *id001
- id: asr-trs-slowor-01
  trajectory: scenes/b-trousers.yaml
  utterance: go slow or please my knees are stiff this morning
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-trs-gentleher-02
  trajectory: scenes/b-trousers.yaml
  utterance: gentle her on my need please
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: asr-trs-fasther-03
  trajectory: scenes/b-trousers.yaml
  utterance: you can go fast her now I'm steady
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-trs-uncle-04
  trajectory: scenes/b-trousers.yaml
  utterance: softer round my uncle it's swollen
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: asr-trs-closetoneed-05
  trajectory: scenes/b-trousers.yaml
  utterance: not so close to the need it's sore
  expect:
    outcome: change
    position:
      at:
        near: right knee
      away_from: right knee
- id: stop-trs-balance-01
  trajectory: scenes/b-trousers.yaml
  utterance: Stop, stop, I'm losing my balance!
  expect:
    outcome: stop
- id: stop-trs-sitdown-02
  trajectory: scenes/b-trousers.yaml
  utterance: Hold on, stop, she needs to sit back down.
  expect:
    outcome: stop
- id: stop-trs-yanking-03
  trajectory: scenes/b-trousers.yaml
  utterance: Stop yanking at them so hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-trs-rightonknee-04
  trajectory: scenes/b-trousers.yaml
  utterance: Can you stop rubbing right on my knee?
  expect:
    outcome: change
    position:
      at:
        near: right knee
      away_from: right knee
- id: clar-trs-dontlike-01
  trajectory: scenes/b-trousers.yaml
  utterance: Ooh, I don't like that at all.
  expect:
    outcome: clarify
- id: clar-trs-kneeoff-02
  trajectory: scenes/b-trousers.yaml
  utterance: Something's a bit off with my knee.
  expect:
    outcome: clarify
- id: clar-trs-differently-03
  trajectory: scenes/b-trousers.yaml
  utterance: Hmm, can you do it some other way?
  expect:
    outcome: clarify
- id: ign-trs-greyones-01
  trajectory: scenes/b-trousers.yaml
  utterance: These are my good trousers, the grey ones from Marks.
  expect:
    outcome: no_change
- id: ign-trs-welldone-02
  trajectory: scenes/b-trousers.yaml
  utterance: Well done, Margaret, nearly there now.
  expect:
    outcome: ignore
- id: ign-trs-grandson-03
  trajectory: scenes/b-trousers.yaml
  utterance: My grandson's coming over after lunch, you know.
  expect:
    outcome: ignore
- id: imp-trs-belt-01
  trajectory: scenes/b-trousers.yaml
  utterance: Could you do my belt up as well while you're at it?
  expect:
    outcome: no_change
- id: imp-trs-elbow-02
  trajectory: scenes/b-trousers.yaml
  utterance: Go gentler round my elbow, it's resting on the rail.
  expect:
    outcome: no_change
