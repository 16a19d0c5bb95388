# cases/heldout55: held-back set, never tune on it (see README.md)
cases:
- id: vel-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: Could you take it a bit slower, love? I go all jumpy with things near my head.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: vel-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: You can speed up, dear, I'm not made of glass.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: Ooh, much slower please, you're making me nervous.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.3, 0.56]
- id: vel-hear-04
  trajectory: scenes/hearing-aids.yaml
  utterance: Slow down round my left ear, that's my bad side.
  expect:
    outcome: change
    velocity:
      at: {near: left ear}
      factor: down
      unchanged: [1, 2, 9, 10]
- id: vel-hear-05
  trajectory: scenes/hearing-aids.yaml
  utterance: Can you go about twenty percent quicker overall?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: frc-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: Ooh, that's pushing a bit hard in my ears.
  expect:
    outcome: change
    force:
      at: &id001 [5, 6, 7, 14, 15, 16]
      factor: [0.45, 0.95]
- id: frc-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: Could you go gentler on her right ear? She had it syringed this week.
  expect:
    outcome: change
    force:
      at: {near: right ear}
      factor: down
- id: frc-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: Push it in a wee bit firmer, it never seats properly first go.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-hear-04
  trajectory: scenes/hearing-aids.yaml
  utterance: Far too heavy-handed. Halve the pressure, would you.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: frc-hear-05
  trajectory: scenes/hearing-aids.yaml
  utterance: A bit more oomph on the left one, it didn't go all the way in.
  expect:
    outcome: change
    force:
      at: {near: left ear}
      factor: [1.05, 1.7]
- id: pos-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: Can you tuck it a touch higher behind my ear?
  expect:
    outcome: change
    position:
      at: {near: right ear}
      direction: up
- id: pos-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: It's sitting too far forward on my ear, bring it further back.
  expect:
    outcome: change
    position:
      at: {near: right ear}
      direction: back
- id: pos-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: Come in a little lower, you're up by my hairline.
  expect:
    outcome: change
    position:
      at: {near: right ear}
      direction: down
- id: pos-hear-04
  trajectory: scenes/hearing-aids.yaml
  utterance: You keep skimming my cheek on the way to my ear.
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      away_from: right cheek
- id: pos-hear-05
  trajectory: scenes/hearing-aids.yaml
  utterance: Nudge it forward slightly, it's ending up too far round the back.
  expect:
    outcome: change
    position:
      at: {near: right ear}
      direction: forward
- id: pos-hear-06
  trajectory: scenes/hearing-aids.yaml
  utterance: Keep further out from my face on the way in, would you?
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      away_from: right cheek
- id: stage-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: Slow right down each time you're coming in toward my head.
  expect:
    outcome: change
    velocity:
      at: [2, 12]
      factor: down
      unchanged: *id001
- id: stage-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: When you're heading away from me you can get a move on.
  expect:
    outcome: change
    velocity:
      at: [9, 18]
      factor: up
      unchanged: *id001
- id: stage-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: Pull away from my ear more slowly, it tugs on the little wire.
  expect:
    outcome: change
    velocity:
      at: [8, 17]
      factor: down
      unchanged: *id001
- id: multi-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: Slower and softer please, my ears are ever so tender today.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: Go a bit quicker, but be gentler on the left ear.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: left ear}
      factor: down
- id: multi-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: Move it back a little and don't press so hard.
  expect:
    outcome: change
    position:
      at: {near: right ear}
      direction: back
    force: {at: all, factor: down}
- id: hist-hear-01
  trajectory: scenes/hearing-aids.yaml
  history:
  - {utterance: Slow down., reply: "global:\n    velocity: 1/2.0\nI'm slowing down."}
  utterance: Slower again, I'm still a bit on edge with it by my ear.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-hear-02
  trajectory: scenes/hearing-aids.yaml
  history:
  - {utterance: 'Gentler on my right ear, please.', reply: "right ear:\n    force: 1/2.0\nI'll be gentler at your right ear."}
  utterance: Hm, actually no, it was better on that ear before.
  expect:
    outcome: change
    force:
      at: {near: right ear}
      factor: up
- id: hist-hear-03
  trajectory: scenes/hearing-aids.yaml
  history:
  - {utterance: 'Could you move it up a bit?', reply: "global:\n    shift:\n        up: 0.02\nI'm moving it up a little."}
  utterance: Wrong way, love.
  expect:
    outcome: change
    position:
      at: {near: right ear}
      direction: down
- id: hist-hear-04
  trajectory: scenes/hearing-aids.yaml
  history:
  - {utterance: 'Hmm, that''s not quite right.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's pressing too hard on my left ear.
  expect:
    outcome: change
    force:
      at: {near: left ear}
      factor: down
- id: hist-hear-05
  trajectory: scenes/hearing-aids.yaml
  history:
  - {utterance: 'A bit quicker, please.', reply: "global:\n    velocity: 1.5\nI'm going a little faster."}
  utterance: You can give it a little more than that, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: asr-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: slow her please I'm not used to these yet
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: be gentle or on my right here please
  expect:
    outcome: change
    force:
      at: {near: right ear}
      factor: down
- id: asr-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: move it father back behind my ear
  expect:
    outcome: change
    position:
      at: {near: right ear}
      direction: back
- id: asr-hear-04
  trajectory: scenes/hearing-aids.yaml
  utterance: you're pressing to hard on my left here
  expect:
    outcome: change
    force:
      at: {near: left ear}
      factor: down
- id: asr-hear-05
  trajectory: scenes/hearing-aids.yaml
  utterance: you can go a little quick her now I'm used to it
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: stop-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: Stop, stop, it's caught in my hair!
  expect: {outcome: stop}
- id: stop-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: Whoa, hang on, stop a sec.
  expect: {outcome: stop}
- id: stop-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: Please stop now, my phone's ringing.
  expect: {outcome: stop}
- id: stop-hear-04
  trajectory: scenes/hearing-aids.yaml
  utterance: Stop fiddling about near my cheek.
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      away_from: right cheek
- id: clar-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: Hmm, that feels a bit funny.
  expect: {outcome: clarify}
- id: clar-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: Something's not right with my left ear.
  expect: {outcome: clarify}
- id: clar-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: Ooh. I'm not sure about that.
  expect: {outcome: clarify}
- id: ign-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: These new ones are ever so much smaller than my old ones.
  expect: {outcome: ignore}
- id: ign-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: Did the audiologist say to charge them every night?
  expect: {outcome: no_change}
- id: ign-hear-03
  trajectory: scenes/hearing-aids.yaml
  utterance: My granddaughter's popping round later with the baby.
  expect: {outcome: ignore}
- id: imp-hear-01
  trajectory: scenes/hearing-aids.yaml
  utterance: Turn the volume up on them while you're there.
  expect: {outcome: no_change}
- id: imp-hear-02
  trajectory: scenes/hearing-aids.yaml
  utterance: Can you clean the wax out of them first?
  expect: {outcome: no_change}
