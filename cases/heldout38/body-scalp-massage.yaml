# cases/heldout38: held-back set, never tune on it (see README.md)
cases:
- id: vel-scalp-slower-01
  trajectory: scenes/scalp-massage.yaml
  utterance: Ooh, could you take it a bit slower? There's no rush.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-scalp-faster-02
  trajectory: scenes/scalp-massage.yaml
  utterance: You can speed up, love, I'm not made of glass.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scalp-crown-03
  trajectory: scenes/scalp-massage.yaml
  utterance: Slow right down on the top of my head.
  expect:
    outcome: change
    velocity:
      at:
        near: crown of head
      factor: down
      unchanged:
        near: back of neck
- id: vel-scalp-nape-04
  trajectory: scenes/scalp-massage.yaml
  utterance: When you get to the back of my neck, go a touch quicker.
  expect:
    outcome: change
    velocity:
      at:
        near: back of neck
      factor: up
      unchanged:
        near: forehead
- id: vel-scalp-much-05
  trajectory: scenes/scalp-massage.yaml
  utterance: It's taking ages, honestly, go loads faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-scalp-firmer-01
  trajectory: scenes/scalp-massage.yaml
  utterance: Press a good bit harder, I can barely feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scalp-gentle-02
  trajectory: scenes/scalp-massage.yaml
  utterance: Ooh, gently does it, you're being a bit rough with me there.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scalp-ear-03
  trajectory: scenes/scalp-massage.yaml
  utterance: Not so hard around my left ear, it's tender there.
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: down
- id: frc-scalp-hairline-04
  trajectory: scenes/scalp-massage.yaml
  utterance: Bit more pressure at the front, by my hairline.
  expect:
    outcome: change
    force:
      at:
        near: forehead
      factor: up
      unchanged:
        near: back of neck
- id: frc-scalp-third-05
  trajectory: scenes/scalp-massage.yaml
  utterance: Can you ease off the pressure by about a third?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.72
- id: pos-scalp-left-01
  trajectory: scenes/scalp-massage.yaml
  utterance: Could you shift over a little to the left?
  expect:
    outcome: change
    position:
      at:
      - 3
      - 4
      - 5
      direction: left
- id: pos-scalp-forward-02
  trajectory: scenes/scalp-massage.yaml
  utterance: Further forward, towards the front, if you can.
  expect:
    outcome: change
    position:
      at:
      - 3
      direction: forward
- id: pos-scalp-rightear-03
  trajectory: scenes/scalp-massage.yaml
  utterance: Keep off my right ear a bit, it's catching it.
  expect:
    outcome: change
    position:
      at:
        near: right ear
      away_from: right ear
- id: pos-scalp-leftear-04
  trajectory: scenes/scalp-massage.yaml
  utterance: Could you get in closer behind my left ear? That's where it's tight.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      toward: left ear
- id: pos-scalp-higher-05
  trajectory: scenes/scalp-massage.yaml
  utterance: Higher up the back of my head, please, you're nearly on my neck.
  expect:
    outcome: change
    position:
      at:
      - 17
      direction: up
- id: pos-scalp-back-06
  trajectory: scenes/scalp-massage.yaml
  utterance: You're too far over my forehead, shift back a bit.
  expect:
    outcome: change
    position:
      at:
      - 3
      direction: back
- id: stage-scalp-leave-01
  trajectory: scenes/scalp-massage.yaml
  utterance: When you're finished and pulling away, you can whizz off quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 19
      - 20
      factor: up
      unchanged: &id001
      - 3
      - 4
      - 5
      - 8
      - 9
      - 13
      - 14
      - 17
      - 18
- id: stage-scalp-start-02
  trajectory: scenes/scalp-massage.yaml
  utterance: Ease in slowly at the beginning, would you? It gives me a start when you land on my head.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: down
      unchanged: *id001
- id: stage-scalp-lift-03
  trajectory: scenes/scalp-massage.yaml
  utterance: Between strokes, when you lift off, don't dawdle.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 10
      - 15
      factor: up
      unchanged: *id001
- id: multi-scalp-01
  trajectory: scenes/scalp-massage.yaml
  utterance: Slower and a bit firmer, please, that's too quick and light.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: multi-scalp-02
  trajectory: scenes/scalp-massage.yaml
  utterance: Lighter on the crown, but you can go faster everywhere else.
  expect:
    outcome: change
    velocity:
      at:
        near: back of neck
      factor: up
    force:
      at:
        near: crown of head
      factor: down
      unchanged:
        near: back of neck
- id: multi-scalp-03
  trajectory: scenes/scalp-massage.yaml
  utterance: Move a little to the right and go easier on the pressure.
  expect:
    outcome: change
    position:
      at:
      - 3
      - 4
      - 5
      direction: right
    force:
      at: all
      factor: down
- id: hist-scalp-more-01
  trajectory: scenes/scalp-massage.yaml
  history:
  - utterance: Could you go a bit slower?
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Slower again than that, if you wouldn't mind, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-scalp-undo-02
  trajectory: scenes/scalp-massage.yaml
  history:
  - utterance: Press harder on the back of my head.
    reply: "back of head:\n    force: 2.0\nI'm pressing harder on the back of your head."
  utterance: Ooh no, I preferred it before, can you put that back?
  expect:
    outcome: change
    force:
      at:
        near: back of head
      factor: down
- id: hist-scalp-answer-03
  trajectory: scenes/scalp-massage.yaml
  history:
  - utterance: That's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's too heavy on the top of my head.
  expect:
    outcome: change
    force:
      at:
        near: crown of head
      factor: down
      unchanged:
        near: back of neck
- id: hist-scalp-meant-04
  trajectory: scenes/scalp-massage.yaml
  history:
  - utterance: Softer behind my left ear.
    reply: "left ear:\n    force: 1/2.0\nI'll be softer behind your left ear."
  utterance: Sorry, I meant my right ear, the left one's fine.
  expect:
    outcome: change
    force:
      at:
        near: right ear
      factor: down
- id: hist-scalp-otherway-05
  trajectory: scenes/scalp-massage.yaml
  history:
  - utterance: Move a touch to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a touch to your left."
  utterance: No, wrong direction, I wanted you to go the opposite way.
  expect:
    outcome: change
    position:
      at:
      - 3
      - 4
      - 5
      direction: right
- id: asr-scalp-01
  trajectory: scenes/scalp-massage.yaml
  utterance: can you be gentle her on the top of my head
  expect:
    outcome: change
    force:
      at:
        near: crown of head
      factor: down
      unchanged:
        near: back of neck
- id: asr-scalp-02
  trajectory: scenes/scalp-massage.yaml
  utterance: bit slow or please your rushing
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-scalp-03
  trajectory: scenes/scalp-massage.yaml
  utterance: press hard or behind my left year
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: up
- id: asr-scalp-04
  trajectory: scenes/scalp-massage.yaml
  utterance: keep away from my write here it's sore
  expect:
    outcome: change
    position:
      at:
        near: right ear
      away_from: right ear
- id: asr-scalp-05
  trajectory: scenes/scalp-massage.yaml
  utterance: can you come a bit further for word
  expect:
    outcome: change
    position:
      at:
      - 3
      direction: forward
- id: stop-scalp-01
  trajectory: scenes/scalp-massage.yaml
  utterance: Stop, stop, that's pulling my hair!
  expect:
    outcome: stop
- id: stop-scalp-02
  trajectory: scenes/scalp-massage.yaml
  utterance: Right, that's enough now, please stop.
  expect:
    outcome: stop
- id: stop-scalp-03
  trajectory: scenes/scalp-massage.yaml
  utterance: Hang on, stop a sec, my glasses are slipping.
  expect:
    outcome: stop
- id: stop-scalp-notstop-04
  trajectory: scenes/scalp-massage.yaml
  utterance: Can you stop digging in so hard at the top?
  expect:
    outcome: change
    force:
      at:
        near: crown of head
      factor: down
- id: clar-scalp-01
  trajectory: scenes/scalp-massage.yaml
  utterance: Hmm. I'm not so sure about this, you know.
  expect:
    outcome: clarify
- id: clar-scalp-02
  trajectory: scenes/scalp-massage.yaml
  utterance: Something about the back of my head isn't right.
  expect:
    outcome: clarify
- id: clar-scalp-03
  trajectory: scenes/scalp-massage.yaml
  utterance: Ooh, that feels funny.
  expect:
    outcome: clarify
- id: ign-scalp-01
  trajectory: scenes/scalp-massage.yaml
  utterance: My daughter's coming round at four with the grandkids.
  expect:
    outcome: ignore
- id: ign-scalp-02
  trajectory: scenes/scalp-massage.yaml
  utterance: Did you catch the snooker on the telly last night?
  expect:
    outcome: no_change
- id: ign-scalp-03
  trajectory: scenes/scalp-massage.yaml
  utterance: I used to have such thick hair when I was young.
  expect:
    outcome: ignore
- id: imp-scalp-01
  trajectory: scenes/scalp-massage.yaml
  utterance: Can you do my feet next while you're at it?
  expect:
    outcome: no_change
- id: imp-scalp-02
  trajectory: scenes/scalp-massage.yaml
  utterance: Could you warm the oil up a bit first?
  expect:
    outcome: no_change
