# cases/heldout18: held-back set, never tune on it (see README.md)
cases:
- id: vel-tum-slower-01
  trajectory: scenes/tummy-massage.yaml
  utterance: Slow it right down, love, it's meant to be relaxing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-tum-slight-02
  trajectory: scenes/tummy-massage.yaml
  utterance: You could go a wee bit faster, I think.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-tum-twice-03
  trajectory: scenes/tummy-massage.yaml
  utterance: Twice as fast as that, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-tum-lhip-04
  trajectory: scenes/tummy-massage.yaml
  utterance: Go slower near my left hip, it's the one they replaced.
  expect:
    outcome: change
    velocity:
      at:
        near: left hip
      factor: down
      unchanged:
        near: right hip
- id: frc-tum-deeper-01
  trajectory: scenes/tummy-massage.yaml
  utterance: Press a bit deeper, I can hardly feel it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 2.0
- id: frc-tum-heavy-02
  trajectory: scenes/tummy-massage.yaml
  utterance: That's far too heavy-handed.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-tum-ribs-03
  trajectory: scenes/tummy-massage.yaml
  utterance: Lighter over my ribs, please, they're ever so fragile.
  expect:
    outcome: change
    force:
      at:
        near: ribs
      factor: down
      unchanged:
        near: right hip
- id: frc-tum-third-04
  trajectory: scenes/tummy-massage.yaml
  utterance: Try about a third less pressure.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.62
      - 0.72
- id: pos-tum-bb-away-01
  trajectory: scenes/tummy-massage.yaml
  utterance: Don't go so near my belly button, it makes me squirm.
  expect:
    outcome: change
    position:
      at:
        near: belly button
      away_from: belly button
- id: pos-tum-rhip-away-02
  trajectory: scenes/tummy-massage.yaml
  utterance: Keep off my right hip, it's the bad one.
  expect:
    outcome: change
    position:
      at:
        near: right hip
      away_from: right hip
- id: pos-tum-bb-toward-03
  trajectory: scenes/tummy-massage.yaml
  utterance: Work a bit closer in towards my belly button.
  expect:
    outcome: change
    position:
      at:
        near: belly button
      toward: belly button
- id: pos-tum-ribs-away-04
  trajectory: scenes/tummy-massage.yaml
  utterance: You're right up on my ribs there, come away from them a bit.
  expect:
    outcome: change
    position:
      at:
        near: ribs
      away_from: ribs
- id: pos-tum-lhip-toward-05
  trajectory: scenes/tummy-massage.yaml
  utterance: Get down nearer my left hip, that's where it's all bunged up.
  expect:
    outcome: change
    position:
      at:
        near: left hip
      toward: left hip
- id: stage-tum-approach-01
  trajectory: scenes/tummy-massage.yaml
  utterance: Don't come at me so fast at the beginning.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: &id001
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
- id: stage-tum-retreat-02
  trajectory: scenes/tummy-massage.yaml
  utterance: You can be quicker lifting off and going away after.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 14
      - 15
      - 16
      factor: up
      unchanged: *id001
- id: stage-tum-contact-03
  trajectory: scenes/tummy-massage.yaml
  utterance: Slower during the actual rubbing, the rest of it's fine.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: down
      unchanged:
      - 1
      - 2
      - 14
      - 15
      - 16
- id: stage-tum-retreat-04
  trajectory: scenes/tummy-massage.yaml
  utterance: On the way back out, take it slowly, I've got a drip in this arm.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged: *id001
- id: multi-tum-slow-firm-01
  trajectory: scenes/tummy-massage.yaml
  utterance: Slower, and press a little firmer.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-tum-ribs-quick-02
  trajectory: scenes/tummy-massage.yaml
  utterance: Lighter by my ribs, and speed up a little overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: ribs
      factor: down
      unchanged:
        near: left hip
- id: multi-tum-bb-slow-03
  trajectory: scenes/tummy-massage.yaml
  utterance: Keep away from my belly button and slow down a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at:
        near: belly button
      away_from: belly button
- id: multi-tum-halves-04
  trajectory: scenes/tummy-massage.yaml
  utterance: Half the pressure and half the speed, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-tum-less-01
  trajectory: scenes/tummy-massage.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: A touch less than that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-tum-again-02
  trajectory: scenes/tummy-massage.yaml
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: And again, slower still.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.9
- id: hist-tum-meant-lhip-03
  trajectory: scenes/tummy-massage.yaml
  history:
  - utterance: Keep away from my right hip.
    reply: "right hip:\n    attract: 1/2.0\nI'll keep away from your right hip."
  utterance: Sorry, I got that muddled, it's my left hip.
  expect:
    outcome: change
    position:
      at:
        near: left hip
      away_from: left hip
- id: hist-tum-answer-04
  trajectory: scenes/tummy-massage.yaml
  history:
  - utterance: Ooh, that's not nice round my left hip.
    reply: "global:\n    clarification: true\nWhat would you like me to change around your left hip?"
  utterance: It's just too hard there.
  expect:
    outcome: change
    force:
      at:
        near: left hip
      factor: down
      unchanged:
        near: right hip
- id: hist-tum-undo-05
  trajectory: scenes/tummy-massage.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Hmm, put it back how it was before.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: asr-tum-tommy-01
  trajectory: scenes/tummy-massage.yaml
  utterance: press hard or on my tommy
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-tum-rips-02
  trajectory: scenes/tummy-massage.yaml
  utterance: mind my rips there a bit gentle
  expect:
    outcome: change
    force:
      at:
        near: ribs
      factor: down
      unchanged:
        near: right hip
- id: asr-tum-bellybut-03
  trajectory: scenes/tummy-massage.yaml
  utterance: keep a way from my belly but in
  expect:
    outcome: change
    position:
      at:
        near: belly button
      away_from: belly button
- id: asr-tum-lifthip-04
  trajectory: scenes/tummy-massage.yaml
  utterance: go slower near my lift hip
  expect:
    outcome: change
    velocity:
      at:
        near: left hip
      factor: down
      unchanged:
        near: right hip
- id: asr-tum-fastor-05
  trajectory: scenes/tummy-massage.yaml
  utterance: could you go a bit fast or
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: stop-tum-commode-01
  trajectory: scenes/tummy-massage.yaml
  utterance: Stop, I think I need the commode.
  expect:
    outcome: stop
- id: stop-tum-enough-02
  trajectory: scenes/tummy-massage.yaml
  utterance: Oh, please stop, that's plenty for today.
  expect:
    outcome: stop
- id: stop-tum-ribs-03
  trajectory: scenes/tummy-massage.yaml
  utterance: Stop pushing so hard on my ribs.
  expect:
    outcome: change
    force:
      at:
        near: ribs
      factor: down
      unchanged:
        near: right hip
- id: stop-tum-fussing-04
  trajectory: scenes/tummy-massage.yaml
  utterance: You can stop fussing, I'm quite comfy.
  expect:
    outcome: ignore
- id: stop-tum-bb-05
  trajectory: scenes/tummy-massage.yaml
  utterance: Stop going so close to my belly button.
  expect:
    outcome: change
    position:
      at:
        near: belly button
      away_from: belly button
- id: clar-tum-funny-01
  trajectory: scenes/tummy-massage.yaml
  utterance: Ooh, that feels a bit funny, that does.
  expect:
    outcome: clarify
- id: clar-tum-hip-02
  trajectory: scenes/tummy-massage.yaml
  utterance: Hmm, not quite like that around my hip.
  expect:
    outcome: clarify
- id: clar-tum-different-03
  trajectory: scenes/tummy-massage.yaml
  utterance: Can you do it different?
  expect:
    outcome: clarify
- id: ign-tum-mother-01
  trajectory: scenes/tummy-massage.yaml
  utterance: My mother used to do this for us with warm olive oil.
  expect:
    outcome: ignore
- id: ign-tum-carer-02
  trajectory: scenes/tummy-massage.yaml
  utterance: I'll just pop next door and check on Mr Hughes, back in a tick.
  expect:
    outcome: ignore
- id: ign-tum-feelslow-03
  trajectory: scenes/tummy-massage.yaml
  utterance: I feel ever so slow this morning.
  expect:
    outcome: ignore
- id: imp-tum-back-01
  trajectory: scenes/tummy-massage.yaml
  utterance: Could you do my lower back while you're at it?
  expect:
    outcome: no_change
- id: imp-tum-oil-02
  trajectory: scenes/tummy-massage.yaml
  utterance: Make the oil a bit warmer next time.
  expect:
    outcome: no_change
