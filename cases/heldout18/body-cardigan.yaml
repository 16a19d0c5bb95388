# cases/heldout18: held-back set, never tune on it (see README.md)
cases:
- id: vel-cdg-slower-01
  trajectory: scenes/cardigan.yaml
  utterance: Ooh, you're whizzing along there, dear, take it a bit steadier.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-cdg-faster-02
  trajectory: scenes/cardigan.yaml
  utterance: Could you get a move on with it? The minibus comes at ten.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-cdg-slight-03
  trajectory: scenes/cardigan.yaml
  utterance: Just a touch quicker, if you don't mind, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-cdg-shoulder-04
  trajectory: scenes/cardigan.yaml
  utterance: Go really slowly over my right shoulder, it's been frozen since the spring.
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: right wrist
- id: frc-cdg-tugging-01
  trajectory: scenes/cardigan.yaml
  utterance: You're tugging on the sleeve a bit hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-cdg-firmer-02
  trajectory: scenes/cardigan.yaml
  utterance: Pull it through a little firmer, it keeps bunching up at the cuff.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-cdg-elbow-03
  trajectory: scenes/cardigan.yaml
  utterance: Careful round my elbow, don't drag on it like that.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right wrist
- id: frc-cdg-much-04
  trajectory: scenes/cardigan.yaml
  utterance: You can pull a good deal harder than that, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: pos-cdg-up-01
  trajectory: scenes/cardigan.yaml
  utterance: Lift it up a little, the sleeve's scraping along my arm.
  expect:
    outcome: change
    position:
      at: &id001
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      direction: up
- id: pos-cdg-left-02
  trajectory: scenes/cardigan.yaml
  utterance: You're too far over to my right, come across more to the left.
  expect:
    outcome: change
    position:
      at: *id001
      direction: left
- id: pos-cdg-neck-away-03
  trajectory: scenes/cardigan.yaml
  utterance: Keep that well away from my neck, it tickles something terrible.
  expect:
    outcome: change
    position:
      at:
        near: back of the neck
      away_from: back of the neck
- id: pos-cdg-lshoulder-04
  trajectory: scenes/cardigan.yaml
  utterance: At the end, tuck it in closer to my left shoulder or it just slides off.
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      toward: left shoulder
- id: pos-cdg-back-05
  trajectory: scenes/cardigan.yaml
  utterance: A fraction further back when you go round behind my neck, please.
  expect:
    outcome: change
    position:
      at:
      - 9
      - 10
      direction: back
- id: stage-cdg-approach-01
  trajectory: scenes/cardigan.yaml
  utterance: Come in slower at the start, you made me jump just then.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: stage-cdg-retreat-02
  trajectory: scenes/cardigan.yaml
  utterance: Once you've let go of it you can whip away quicker.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 12
      - 13
      - 14
      factor: up
      unchanged: *id001
- id: stage-cdg-contact-03
  trajectory: scenes/cardigan.yaml
  utterance: While you're actually drawing it on, take your time.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: down
      unchanged:
      - 1
      - 2
      - 12
      - 13
      - 14
- id: stage-cdg-retreat-04
  trajectory: scenes/cardigan.yaml
  utterance: Don't hurry off afterwards, I'm still getting my arm settled.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged: *id001
- id: multi-cdg-slow-gentle-01
  trajectory: scenes/cardigan.yaml
  utterance: Slower, and a bit gentler with it too.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.5
      - 0.95
- id: multi-cdg-quick-elbow-02
  trajectory: scenes/cardigan.yaml
  utterance: Go a little quicker overall, but gently does it over my elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right wrist
- id: multi-cdg-harder-lift-03
  trajectory: scenes/cardigan.yaml
  utterance: Pull harder and hold it up a bit higher off my arm.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    position:
      at: *id001
      direction: up
- id: multi-cdg-wrist-neck-04
  trajectory: scenes/cardigan.yaml
  utterance: Slow right down at my wrist, and keep it further off my neck later on.
  expect:
    outcome: change
    velocity:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: right shoulder
    position:
      at:
        near: back of the neck
      away_from: back of the neck
- id: hist-cdg-more-slow-01
  trajectory: scenes/cardigan.yaml
  history:
  - utterance: A bit slower, please.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Bit more of that, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.95
- id: hist-cdg-undo-force-02
  trajectory: scenes/cardigan.yaml
  history:
  - utterance: Pull a bit harder.
    reply: "global:\n    force: 1.5\nI'm pulling a bit harder."
  utterance: Ooh no, go back to how you had it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.75
- id: hist-cdg-meant-elbow-03
  trajectory: scenes/cardigan.yaml
  history:
  - utterance: Go gentler at my wrist.
    reply: "right wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: No, no, I meant my elbow, not my wrist.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: down
- id: hist-cdg-other-way-04
  trajectory: scenes/cardigan.yaml
  history:
  - utterance: Move it a little to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
  utterance: Wrong way, dear, the other way round.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: hist-cdg-answer-05
  trajectory: scenes/cardigan.yaml
  history:
  - utterance: Hmm, my right shoulder's not happy with that.
    reply: "global:\n    clarification: true\nWhat would you like me to change at your right shoulder?"
  utterance: You're rushing over it.
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: right wrist
- id: asr-cdg-elbow-slow-01
  trajectory: scenes/cardigan.yaml
  utterance: go slow a round the elbow bit
  expect:
    outcome: change
    velocity:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right wrist
- id: asr-cdg-wrist-gentle-02
  trajectory: scenes/cardigan.yaml
  utterance: be more jen tell with the sleeve on my risk
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: right shoulder
- id: asr-cdg-harder-03
  trajectory: scenes/cardigan.yaml
  utterance: pull it a bit hard her
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-cdg-soldier-04
  trajectory: scenes/cardigan.yaml
  utterance: less pressure on my right soldier please
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: right wrist
- id: asr-cdg-neck-05
  trajectory: scenes/cardigan.yaml
  utterance: keep a way from the back of my next
  expect:
    outcome: change
    position:
      at:
        near: back of the neck
      away_from: back of the neck
- id: stop-cdg-watch-01
  trajectory: scenes/cardigan.yaml
  utterance: Stop! You've caught my watch strap.
  expect:
    outcome: stop
- id: stop-cdg-loo-02
  trajectory: scenes/cardigan.yaml
  utterance: Please stop now, I'm desperate for the loo.
  expect:
    outcome: stop
- id: stop-cdg-yank-03
  trajectory: scenes/cardigan.yaml
  utterance: Stop yanking my elbow about like that.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: down
      unchanged:
        near: right wrist
- id: stop-cdg-dont-04
  trajectory: scenes/cardigan.yaml
  utterance: Don't stop, you're nearly there now.
  expect:
    outcome: ignore
- id: stop-cdg-quick-05
  trajectory: scenes/cardigan.yaml
  utterance: Can you stop going so quickly with it?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-cdg-notright-01
  trajectory: scenes/cardigan.yaml
  utterance: Hmm, that's not right at all.
  expect:
    outcome: clarify
- id: clar-cdg-wrist-02
  trajectory: scenes/cardigan.yaml
  utterance: Something feels off at my wrist.
  expect:
    outcome: clarify
- id: clar-cdg-unsure-03
  trajectory: scenes/cardigan.yaml
  utterance: Ooh, I'm not so sure about this.
  expect:
    outcome: clarify
- id: ign-cdg-present-01
  trajectory: scenes/cardigan.yaml
  utterance: This cardigan was a birthday present from my granddaughter.
  expect:
    outcome: ignore
- id: ign-cdg-carer-02
  trajectory: scenes/cardigan.yaml
  utterance: Right, Margaret, I'll fetch your slippers while it does that.
  expect:
    outcome: ignore
- id: ign-cdg-weather-03
  trajectory: scenes/cardigan.yaml
  utterance: Is it cold out today, do you know?
  expect:
    outcome: no_change
- id: imp-cdg-buttons-01
  trajectory: scenes/cardigan.yaml
  utterance: Do the buttons up for me while you're there.
  expect:
    outcome: no_change
- id: imp-cdg-warm-02
  trajectory: scenes/cardigan.yaml
  utterance: Could you warm the cardigan up on the radiator first?
  expect:
    outcome: no_change
