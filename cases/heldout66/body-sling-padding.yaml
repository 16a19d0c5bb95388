# cases/heldout66: held-back set, never tune on it (see README.md)
cases:
- id: vel-sling-forever-01
  trajectory: scenes/sling-padding.yaml
  utterance: Could you go quicker? This is taking forever.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-sling-neck-slow-02
  trajectory: scenes/sling-padding.yaml
  utterance: Slow right down by my neck, it makes me nervous.
  expect:
    outcome: change
    velocity:
      at: {near: neck}
      factor: [0.33, 0.6]
      unchanged: {near: left elbow}
- id: vel-sling-twenty-03
  trajectory: scenes/sling-padding.yaml
  utterance: About twenty percent slower, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.76, 0.87]
- id: vel-sling-forearm-04
  trajectory: scenes/sling-padding.yaml
  utterance: You can speed up a touch along my forearm.
  expect:
    outcome: change
    velocity:
      at: {near: left forearm}
      factor: [1.05, 1.7]
      unchanged: {near: left shoulder}
- id: vel-sling-shoulder-slow-05
  trajectory: scenes/sling-padding.yaml
  utterance: No rush over the shoulder, take it nice and slow.
  expect:
    outcome: change
    velocity:
      at: {near: left shoulder}
      factor: down
      unchanged: {near: left wrist}
- id: frc-sling-elbow-firm-01
  trajectory: scenes/sling-padding.yaml
  utterance: Firmer at the elbow, the pad keeps slipping out.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
- id: frc-sling-neck-gentle-02
  trajectory: scenes/sling-padding.yaml
  utterance: Much gentler on the side of my neck, it's very sensitive there.
  expect:
    outcome: change
    force:
      at: {near: neck}
      factor: [0.33, 0.56]
      unchanged: {near: left elbow}
- id: frc-sling-bit-much-03
  trajectory: scenes/sling-padding.yaml
  utterance: That's a bit too much pressure overall.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-sling-push-in-04
  trajectory: scenes/sling-padding.yaml
  utterance: Push the padding in harder, it's not staying put.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-sling-wrist-half-05
  trajectory: scenes/sling-padding.yaml
  utterance: Only about half as firm at my wrist, please.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [0.45, 0.6]
      unchanged: {near: left shoulder}
- id: pos-sling-away-neck-01
  trajectory: scenes/sling-padding.yaml
  utterance: Stay a bit further away from my neck, will you.
  expect:
    outcome: change
    position:
      at: {near: neck}
      away_from: neck
- id: pos-sling-close-shoulder-02
  trajectory: scenes/sling-padding.yaml
  utterance: Get right in close to my shoulder with that pad.
  expect:
    outcome: change
    position:
      at: {near: left shoulder}
      toward: left shoulder
- id: pos-sling-up-arm-03
  trajectory: scenes/sling-padding.yaml
  utterance: Work your way further up my arm from the wrist.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-sling-down-shoulder-04
  trajectory: scenes/sling-padding.yaml
  utterance: Come down off my neck onto the shoulder proper.
  expect:
    outcome: change
    position:
      at: {near: neck}
      toward: left shoulder
- id: pos-sling-elbow-end-05
  trajectory: scenes/sling-padding.yaml
  utterance: Nearer the elbow end, please, that's where it rubs.
  expect:
    outcome: change
    position:
      at: {near: left forearm}
      toward: left elbow
- id: pos-sling-wrist-broken-06
  trajectory: scenes/sling-padding.yaml
  utterance: Not so close to my wrist, that's where it's broken.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: stage-sling-come-at-01
  trajectory: scenes/sling-padding.yaml
  utterance: Slower when you come at me to start with, it's a bit unnerving.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 8, 9, 12, 13, 14, 17, 18]
- id: stage-sling-moving-off-02
  trajectory: scenes/sling-padding.yaml
  utterance: When you've finished and you're moving off, you can go faster.
  expect:
    outcome: change
    velocity:
      at: [20, 21]
      factor: up
      unchanged: *id001
- id: stage-sling-back-off-03
  trajectory: scenes/sling-padding.yaml
  utterance: Back off at a gentler pace when you're done.
  expect:
    outcome: change
    velocity:
      at: [20, 21]
      factor: down
      unchanged: *id001
- id: multi-sling-fast-soft-01
  trajectory: scenes/sling-padding.yaml
  utterance: Faster, but not as hard.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}
- id: multi-sling-neck-forearm-02
  trajectory: scenes/sling-padding.yaml
  utterance: Lighter on my neck and a bit quicker along the forearm.
  expect:
    outcome: change
    force:
      at: {near: neck}
      factor: down
      unchanged: {near: left elbow}
    velocity:
      at: {near: left forearm}
      factor: up
      unchanged: {near: left shoulder}
- id: multi-sling-shoulder-close-slow-03
  trajectory: scenes/sling-padding.yaml
  utterance: Closer in to the shoulder and slow it down a bit there.
  expect:
    outcome: change
    position:
      at: {near: left shoulder}
      toward: left shoulder
    velocity:
      at: {near: left shoulder}
      factor: down
- id: multi-sling-half-speed-more-press-04
  trajectory: scenes/sling-padding.yaml
  utterance: Half the speed and a bit more pressure.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
    force:
      at: all
      factor: [1.05, 1.7]
- id: hist-sling-even-softer-01
  trajectory: scenes/sling-padding.yaml
  history:
  - {utterance: Gentler on my elbow., reply: "left elbow:\n    force: 1/2.0\nI'm being gentler at your elbow."}
  utterance: Softer still, it's still a bit much there.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: hist-sling-forget-02
  trajectory: scenes/sling-padding.yaml
  history:
  - {utterance: Slow down a bit., reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: Actually forget I said that, it was better how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.3, 1.7]
- id: hist-sling-answer-close-03
  trajectory: scenes/sling-padding.yaml
  history:
  - {utterance: 'Hmm, that''s not great by my neck.', reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change near your neck?"}
  utterance: Just don't come in so close.
  expect:
    outcome: change
    position:
      at: {near: neck}
      away_from: neck
- id: hist-sling-meant-wrist-04
  trajectory: scenes/sling-padding.yaml
  history:
  - {utterance: Press harder at the elbow., reply: "left elbow:\n    force: 2.0\nI'm pressing harder at your elbow."}
  utterance: No, not the elbow, I meant my wrist.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: up
- id: hist-sling-tad-faster-05
  trajectory: scenes/sling-padding.yaml
  history:
  - {utterance: A bit faster on the shoulder., reply: "left shoulder:\n    velocity: 1.5\nI'm going a little faster\
      \ at your shoulder."}
  utterance: Mm, go a tad faster still there.
  expect:
    outcome: change
    velocity:
      at: {near: left shoulder}
      factor: up
      unchanged: {near: left wrist}
- id: asr-sling-risk-01
  trajectory: scenes/sling-padding.yaml
  utterance: bit softer at my risk please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
- id: asr-sling-soldier-02
  trajectory: scenes/sling-padding.yaml
  utterance: can you push harder on the top of my soldier
  expect:
    outcome: change
    force:
      at: {near: left shoulder}
      factor: up
- id: asr-sling-gentle-or-03
  trajectory: scenes/sling-padding.yaml
  utterance: be gentle or round my neck
  expect:
    outcome: change
    force:
      at: {near: neck}
      factor: down
- id: asr-sling-quick-her-04
  trajectory: scenes/sling-padding.yaml
  utterance: go quick her past the elbow
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: up
- id: stop-sling-slipping-01
  trajectory: scenes/sling-padding.yaml
  utterance: Stop! My arm's slipping out of the sling.
  expect: {outcome: stop}
- id: stop-sling-pulling-02
  trajectory: scenes/sling-padding.yaml
  utterance: Please, please stop, that's pulling on my neck.
  expect: {outcome: stop}
- id: stop-sling-right-now-03
  trajectory: scenes/sling-padding.yaml
  utterance: I need you to stop right now.
  expect: {outcome: stop}
- id: stop-sling-not-neck-04
  trajectory: scenes/sling-padding.yaml
  utterance: Stop going so close to my neck.
  expect:
    outcome: change
    position:
      at: {near: neck}
      away_from: neck
- id: clar-sling-not-sure-01
  trajectory: scenes/sling-padding.yaml
  utterance: Ehh, I don't know about this, dear.
  expect: {outcome: clarify}
- id: clar-sling-sit-shoulder-02
  trajectory: scenes/sling-padding.yaml
  utterance: That's not how it's meant to sit on my shoulder.
  expect: {outcome: clarify}
- id: clar-sling-not-wanted-03
  trajectory: scenes/sling-padding.yaml
  utterance: Hang on, that's not what I wanted.
  expect: {outcome: clarify}
- id: ign-sling-ladder-01
  trajectory: scenes/sling-padding.yaml
  utterance: I fell off the step ladder putting the curtains up, can you believe it.
  expect: {outcome: ignore}
- id: ign-sling-kettle-02
  trajectory: scenes/sling-padding.yaml
  utterance: The kettle's just boiled if anyone fancies a cuppa.
  expect: {outcome: ignore}
- id: ign-sling-six-weeks-03
  trajectory: scenes/sling-padding.yaml
  utterance: Six weeks in this thing, the consultant reckons.
  expect: {outcome: ignore}
- id: imp-sling-right-wrist-01
  trajectory: scenes/sling-padding.yaml
  utterance: Can you do my right wrist as well?
  expect: {outcome: no_change}
- id: imp-sling-thicker-02
  trajectory: scenes/sling-padding.yaml
  utterance: Make the padding thicker, would you?
  expect: {outcome: no_change}
