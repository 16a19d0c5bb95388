# cases/heldout38: held-back set, never tune on it (see README.md)
cases:
- id: vel-bicep-brisk-01
  trajectory: scenes/biceps-massage.yaml
  utterance: That's a bit brisk, can you slow it down some?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-bicep-twice-02
  trajectory: scenes/biceps-massage.yaml
  utterance: Could you go twice as fast? I've got the physio at eleven.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-bicep-elbow-03
  trajectory: scenes/biceps-massage.yaml
  utterance: Take your time over my elbow.
  expect:
    outcome: change
    velocity:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right shoulder
- id: vel-bicep-shoulder-04
  trajectory: scenes/biceps-massage.yaml
  utterance: Nip over the shoulder bit a little quicker.
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: right elbow
- id: vel-bicep-half-05
  trajectory: scenes/biceps-massage.yaml
  utterance: Could you go at about half the speed you're going now?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.47
      - 0.53
- id: frc-bicep-toomuch-01
  trajectory: scenes/biceps-massage.yaml
  utterance: Ow, that's far too much pressure.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-bicep-knotted-02
  trajectory: scenes/biceps-massage.yaml
  utterance: You can lean in a bit more, the muscle's really knotted.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-bicep-elbow-03
  trajectory: scenes/biceps-massage.yaml
  utterance: Go easy on the inside of my elbow, it bruises easily.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right shoulder
- id: frc-bicep-shoulder-04
  trajectory: scenes/biceps-massage.yaml
  utterance: Firmer at the top by my shoulder, please.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: right elbow
- id: frc-bicep-percent-05
  trajectory: scenes/biceps-massage.yaml
  utterance: Put about twenty percent more pressure on.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.15
      - 1.25
- id: pos-bicep-upchain-01
  trajectory: scenes/biceps-massage.yaml
  utterance: Start a bit further up my arm, you're right on the crease of my elbow.
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      toward: right upper arm
- id: pos-bicep-downchain-02
  trajectory: scenes/biceps-massage.yaml
  utterance: Come down my arm a touch, you're going too high up on the shoulder.
  expect:
    outcome: change
    position:
      at:
        near: right shoulder
      toward: right upper arm
- id: pos-bicep-awayelbow-03
  trajectory: scenes/biceps-massage.yaml
  utterance: Keep clear of the elbow joint itself, it's sore.
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      away_from: right elbow
- id: pos-bicep-toshoulder-04
  trajectory: scenes/biceps-massage.yaml
  utterance: Get closer into the shoulder on each stroke.
  expect:
    outcome: change
    position:
      at:
        near: right shoulder
      toward: right shoulder
- id: pos-bicep-middle-05
  trajectory: scenes/biceps-massage.yaml
  utterance: Stay nearer the middle of my upper arm.
  expect:
    outcome: change
    position:
      at:
        near: right upper arm
      toward: right upper arm
- id: pos-bicep-higher-06
  trajectory: scenes/biceps-massage.yaml
  utterance: Higher up, please, right up to the top of my arm.
  expect:
    outcome: change
    position:
      at:
        near: right upper arm
      toward: right shoulder
- id: stage-bicep-in-01
  trajectory: scenes/biceps-massage.yaml
  utterance: On the way in, come at me a bit slower.
  expect:
    outcome: change
    velocity:
      at:
      - 2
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
- id: stage-bicep-back-02
  trajectory: scenes/biceps-massage.yaml
  utterance: Once you're done you can zip back to where you started.
  expect:
    outcome: change
    velocity:
      at:
      - 16
      - 17
      factor: up
      unchanged: *id001
- id: stage-bicep-lift-03
  trajectory: scenes/biceps-massage.yaml
  utterance: When you lift off at the shoulder after each stroke, go steadier.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 11
      - 16
      factor: down
      unchanged: *id001
- id: multi-bicep-01
  trajectory: scenes/biceps-massage.yaml
  utterance: Lighter on my elbow and a bit quicker overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right shoulder
- id: multi-bicep-02
  trajectory: scenes/biceps-massage.yaml
  utterance: Slow down and dig in a lot harder, it's a deep ache.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: multi-bicep-03
  trajectory: scenes/biceps-massage.yaml
  utterance: Closer to the shoulder and a touch firmer there.
  expect:
    outcome: change
    position:
      at:
        near: right shoulder
      toward: right shoulder
    force:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: right elbow
- id: hist-bicep-more-01
  trajectory: scenes/biceps-massage.yaml
  history:
  - utterance: A little firmer, please.
    reply: "global:\n    force: 1.5\nI'm pressing a little firmer."
  utterance: Mm, a bit more again.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: hist-bicep-forget-02
  trajectory: scenes/biceps-massage.yaml
  history:
  - utterance: Slow down near my shoulder.
    reply: "right shoulder:\n    velocity: 1/2.0\nI'm slowing down near your shoulder."
  utterance: Actually, forget that, it was fine before.
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: right elbow
- id: hist-bicep-answer-03
  trajectory: scenes/biceps-massage.yaml
  history:
  - utterance: Hmm, that's a bit odd.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're going too fast over the elbow.
  expect:
    outcome: change
    velocity:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right shoulder
- id: hist-bicep-meant-04
  trajectory: scenes/biceps-massage.yaml
  history:
  - utterance: Be gentler on my shoulder.
    reply: "right shoulder:\n    force: 1/2.0\nI'll be gentler on your shoulder."
  utterance: No, no, my elbow, not my shoulder.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: down
- id: hist-bicep-toomuch-05
  trajectory: scenes/biceps-massage.yaml
  history:
  - utterance: Go a lot faster.
    reply: "global:\n    velocity: 2.5\nI'm going a lot faster."
  utterance: Whoa, that's too much, back off a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bicep-01
  trajectory: scenes/biceps-massage.yaml
  utterance: go slow were round my elbow
  expect:
    outcome: change
    velocity:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right shoulder
- id: asr-bicep-02
  trajectory: scenes/biceps-massage.yaml
  utterance: little firm are please
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-bicep-03
  trajectory: scenes/biceps-massage.yaml
  utterance: not so hard on my soldier
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: right elbow
- id: asr-bicep-04
  trajectory: scenes/biceps-massage.yaml
  utterance: go father up my arm
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      toward: right upper arm
- id: asr-bicep-05
  trajectory: scenes/biceps-massage.yaml
  utterance: your pressing to heart
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-bicep-01
  trajectory: scenes/biceps-massage.yaml
  utterance: Stop! That's really hurting.
  expect:
    outcome: stop
- id: stop-bicep-02
  trajectory: scenes/biceps-massage.yaml
  utterance: Could you stop now, please, I need the loo.
  expect:
    outcome: stop
- id: stop-bicep-03
  trajectory: scenes/biceps-massage.yaml
  utterance: Stop please, the cream's dripping on my trousers.
  expect:
    outcome: stop
- id: stop-bicep-notstop-04
  trajectory: scenes/biceps-massage.yaml
  utterance: Can you stop going so near my elbow?
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      away_from: right elbow
- id: clar-bicep-01
  trajectory: scenes/biceps-massage.yaml
  utterance: Nah, I don't like that much.
  expect:
    outcome: clarify
- id: clar-bicep-02
  trajectory: scenes/biceps-massage.yaml
  utterance: My elbow feels a bit weird with that.
  expect:
    outcome: clarify
- id: clar-bicep-03
  trajectory: scenes/biceps-massage.yaml
  utterance: Could you try doing it a different way?
  expect:
    outcome: clarify
- id: ign-bicep-01
  trajectory: scenes/biceps-massage.yaml
  utterance: This cream smells lovely, like lavender.
  expect:
    outcome: ignore
- id: ign-bicep-02
  trajectory: scenes/biceps-massage.yaml
  utterance: I was a bricklayer for forty years, you know.
  expect:
    outcome: ignore
- id: ign-bicep-03
  trajectory: scenes/biceps-massage.yaml
  utterance: What's the weather meant to be like tomorrow?
  expect:
    outcome: no_change
- id: imp-bicep-01
  trajectory: scenes/biceps-massage.yaml
  utterance: Can you rub some into my knee after?
  expect:
    outcome: no_change
- id: imp-bicep-02
  trajectory: scenes/biceps-massage.yaml
  utterance: Can you make the cream a bit less cold?
  expect:
    outcome: no_change
