# cases/heldout22: held-back set, never tune on it (see README.md)
cases:
- id: vel-lym-bit-quick-01
  trajectory: scenes/lymph-arm.yaml
  utterance: Ooh, that's a bit quick for me, love. Can you take it slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-lym-much-slower-02
  trajectory: scenes/lymph-arm.yaml
  utterance: The nurse said these strokes should be really slow, much slower than you're doing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-lym-touch-faster-03
  trajectory: scenes/lymph-arm.yaml
  utterance: You can speed it up a touch, I'm not made of glass.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-lym-twice-04
  trajectory: scenes/lymph-arm.yaml
  utterance: Could you do it twice as fast? The physio's coming at eleven.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-lym-elbow-slow-05
  trajectory: scenes/lymph-arm.yaml
  utterance: Slow down as you go over my elbow, would you?
  expect:
    outcome: change
    velocity:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: frc-lym-feather-01
  trajectory: scenes/lymph-arm.yaml
  utterance: That's too firm for lymph drainage, it's meant to be feather light.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-lym-harder-02
  trajectory: scenes/lymph-arm.yaml
  utterance: Harder, dear, I can hardly feel anything on that arm.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-lym-underarm-ease-03
  trajectory: scenes/lymph-arm.yaml
  utterance: Ease off under my arm, it's still tender from the operation.
  expect:
    outcome: change
    force:
      at: {near: right armpit}
      factor: down
      unchanged: {near: right wrist}
- id: frc-lym-forearm-firmer-04
  trajectory: scenes/lymph-arm.yaml
  utterance: Just a tiny bit firmer on my forearm.
  expect:
    outcome: change
    force:
      at: {near: right wrist}
      factor: [1.03, 1.6]
      unchanged: {near: right shoulder}
- id: frc-lym-halve-05
  trajectory: scenes/lymph-arm.yaml
  utterance: Can you halve the pressure? The skin's very thin on that arm.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-lym-armpit-closer-01
  trajectory: scenes/lymph-arm.yaml
  utterance: Can you bring the strokes right up into my armpit? That's where it's meant to drain to.
  expect:
    outcome: change
    position:
      at: {near: right armpit}
      toward: right armpit
- id: pos-lym-shoulder-away-02
  trajectory: scenes/lymph-arm.yaml
  utterance: Not so close to my shoulder, it's a bit sore on top.
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      away_from: right shoulder
- id: pos-lym-wrist-scab-03
  trajectory: scenes/lymph-arm.yaml
  utterance: Start a bit further up from my wrist, I've got a scab just there.
  expect:
    outcome: change
    position:
      at: {near: right wrist}
      toward: right elbow
- id: pos-lym-past-elbow-04
  trajectory: scenes/lymph-arm.yaml
  utterance: When you get to my elbow, go a little higher up the arm.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      toward: right shoulder
- id: pos-lym-elbow-keepoff-05
  trajectory: scenes/lymph-arm.yaml
  utterance: Keep off the inside of my elbow, that's where they took the blood this morning.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: stage-lym-approach-slow-01
  trajectory: scenes/lymph-arm.yaml
  utterance: Take your time coming over to me, don't rush at me like that.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 6, 7, 10, 11, 12]
- id: stage-lym-leave-fast-02
  trajectory: scenes/lymph-arm.yaml
  utterance: Once you've finished the arm you can whizz off as quick as you like.
  expect:
    outcome: change
    velocity:
      at: [14, 15]
      factor: up
      unchanged: [3, 4, 6, 7, 10, 11, 12]
- id: stage-lym-pullback-03
  trajectory: scenes/lymph-arm.yaml
  utterance: Go a little slower when you pull back at the end, it makes me jump.
  expect:
    outcome: change
    velocity:
      at: [14, 15]
      factor: [0.6, 0.95]
      unchanged: [3, 4, 6, 7, 10, 11, 12]
- id: stage-lym-approach-fast-04
  trajectory: scenes/lymph-arm.yaml
  utterance: You can come in faster at the start, it's only the massage bit that needs to be slow.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 6, 7, 10, 11, 12]
- id: multi-lym-slow-light-01
  trajectory: scenes/lymph-arm.yaml
  utterance: Slower and lighter, it's supposed to be a gentle drain, not a deep massage.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-lym-armpit-soft-quick-02
  trajectory: scenes/lymph-arm.yaml
  utterance: Softer round the armpit, and you can speed the whole thing up a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: right armpit}
      factor: down
      unchanged: {near: right wrist}
- id: multi-lym-elbow-shoulder-03
  trajectory: scenes/lymph-arm.yaml
  utterance: Gentler on the elbow, and stay a bit further off my shoulder.
  expect:
    outcome: change
    force:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right wrist}
    position:
      at: {near: right shoulder}
      away_from: right shoulder
- id: hist-lym-slower-still-01
  trajectory: scenes/lymph-arm.yaml
  history:
  - utterance: Slower, please.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: That's better, maybe just a little slower still.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: hist-lym-armpit-more-02
  trajectory: scenes/lymph-arm.yaml
  history:
  - utterance: Lighter at my armpit.
    reply: "right armpit:\n    force: 1/2.0\nI'll be lighter at your armpit."
  utterance: A bit more again, it still stings under there.
  expect:
    outcome: change
    force:
      at: {near: right armpit}
      factor: down
      unchanged: {near: right wrist}
- id: hist-lym-undo-fast-03
  trajectory: scenes/lymph-arm.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: No, that's far too much, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: hist-lym-meant-wrist-04
  trajectory: scenes/lymph-arm.yaml
  history:
  - utterance: Press harder on my elbow.
    reply: "right elbow:\n    force: 2.0\nI'm pressing harder at your elbow."
  utterance: Sorry, not my elbow, I meant my wrist.
  expect:
    outcome: change
    force:
      at: {near: right wrist}
      factor: up
- id: hist-lym-clarify-answer-05
  trajectory: scenes/lymph-arm.yaml
  history:
  - utterance: Hmm, my elbow doesn't feel right.
    reply: "global:\n    clarification: true\nWhat doesn't feel right about your elbow?"
  utterance: You're whizzing over it far too fast.
  expect:
    outcome: change
    velocity:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: hist-lym-other-way-06
  trajectory: scenes/lymph-arm.yaml
  history:
  - utterance: Keep away from my shoulder.
    reply: "right shoulder:\n    attract: 1/2.0\nI'll keep further from your shoulder."
  utterance: Other way round, actually, closer to the shoulder was nicer.
  expect:
    outcome: change
    position:
      at: [3, 4]
      toward: right shoulder
- id: asr-lym-armpit-gentle-01
  trajectory: scenes/lymph-arm.yaml
  utterance: gentle or on the arm pit its sore
  expect:
    outcome: change
    force:
      at: {near: right armpit}
      factor: down
      unchanged: {near: right wrist}
- id: asr-lym-slow-or-02
  trajectory: scenes/lymph-arm.yaml
  utterance: slow or please its to quick for me
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-lym-right-rest-03
  trajectory: scenes/lymph-arm.yaml
  utterance: less pressure on my right rest
  expect:
    outcome: change
    force:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right shoulder}
- id: asr-lym-bit-moor-04
  trajectory: scenes/lymph-arm.yaml
  history:
  - utterance: Faster, please.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: a little bit moor
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-lym-hard-or-05
  trajectory: scenes/lymph-arm.yaml
  utterance: press hard or near the elbows
  expect:
    outcome: change
    force:
      at: {near: right elbow}
      factor: up
      unchanged: {near: right shoulder}
- id: stop-lym-cramp-01
  trajectory: scenes/lymph-arm.yaml
  utterance: Stop! Stop, my arm's gone into a cramp.
  expect:
    outcome: stop
- id: stop-lym-loo-02
  trajectory: scenes/lymph-arm.yaml
  utterance: Please stop now, I need to pop to the loo.
  expect:
    outcome: stop
- id: stop-lym-not-pushing-03
  trajectory: scenes/lymph-arm.yaml
  utterance: Stop pushing so hard into my armpit.
  expect:
    outcome: change
    force:
      at: {near: right armpit}
      factor: down
      unchanged: {near: right wrist}
- id: stop-lym-not-dontstop-04
  trajectory: scenes/lymph-arm.yaml
  utterance: Don't stop, that's really easing the swelling.
  expect:
    outcome: ignore
- id: clar-lym-notright-01
  trajectory: scenes/lymph-arm.yaml
  utterance: Hmm, no, I don't think that's right.
  expect:
    outcome: clarify
- id: clar-lym-elbow-02
  trajectory: scenes/lymph-arm.yaml
  utterance: Something's not quite right round my elbow.
  expect:
    outcome: clarify
- id: clar-lym-nurse-03
  trajectory: scenes/lymph-arm.yaml
  utterance: That's not how the nurse does it at the clinic.
  expect:
    outcome: clarify
- id: ign-lym-sister-01
  trajectory: scenes/lymph-arm.yaml
  utterance: My sister had this done after her mastectomy, you know.
  expect:
    outcome: ignore
- id: ign-lym-postman-02
  trajectory: scenes/lymph-arm.yaml
  utterance: Oh, that'll be the postman at the door.
  expect:
    outcome: ignore
- id: imp-lym-left-arm-01
  trajectory: scenes/lymph-arm.yaml
  utterance: Can you do my left arm as well after this one?
  expect:
    outcome: no_change
- id: imp-lym-warm-cream-02
  trajectory: scenes/lymph-arm.yaml
  utterance: Could you warm the cream up first? It's freezing.
  expect:
    outcome: no_change
