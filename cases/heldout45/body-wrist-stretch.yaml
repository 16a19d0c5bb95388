# cases/heldout45: held-back set, never tune on it (see README.md)
cases:
- id: vel-wst-no-rush-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: Slow down, would you? My hand's not going anywhere.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-wst-wee-bit-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: You could go a wee bit faster than that, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-wst-wrist-right-down-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: Slow right down over my wrist.
  expect:
    outcome: change
    velocity:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: vel-wst-forearm-quicker-04
  trajectory: scenes/wrist-stretch.yaml
  utterance: Quicker along the forearm, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: {near: right forearm}
      factor: up
      unchanged: [1, 17]
- id: vel-wst-twice-speed-05
  trajectory: scenes/wrist-stretch.yaml
  utterance: Go about twice the speed you're going now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.85, 2.15]
- id: frc-wst-palm-harder-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: Push a bit harder on my palm, I want a proper stretch.
  expect:
    outcome: change
    force:
      at: {near: right hand}
      factor: up
      unchanged: {near: right elbow}
- id: frc-wst-fingers-too-much-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: Ow, that's too much on my fingers.
  expect:
    outcome: change
    force:
      at: {near: right fingers}
      factor: down
      unchanged: {near: right elbow}
- id: frc-wst-forearm-firmer-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: Firmer along my forearm, please, it's all knotted.
  expect:
    outcome: change
    force:
      at: {near: right forearm}
      factor: up
- id: frc-wst-ease-touch-04
  trajectory: scenes/wrist-stretch.yaml
  utterance: Could you ease off the pressure a touch? My joints aren't what they were.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-wst-carer-lot-more-05
  trajectory: scenes/wrist-stretch.yaml
  utterance: He can barely feel it, give it a lot more pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: pos-wst-up-from-wrist-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: A bit further up from my wrist, that's where it's tight.
  expect:
    outcome: change
    position:
      at: {near: right wrist}
      toward: right forearm
- id: pos-wst-nearer-wrist-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: Not so far down my hand, stay nearer my wrist.
  expect:
    outcome: change
    position:
      at: {near: right hand}
      away_from: right hand
- id: pos-wst-funny-bone-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: Keep away from my elbow, it's the funny bone.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: pos-wst-closer-wrist-04
  trajectory: scenes/wrist-stretch.yaml
  utterance: Get a bit closer in at my wrist.
  expect:
    outcome: change
    position:
      at: {near: right wrist}
      toward: right wrist
- id: pos-wst-down-forearm-05
  trajectory: scenes/wrist-stretch.yaml
  utterance: Lower down my forearm, closer to the hand.
  expect:
    outcome: change
    position:
      at: {near: right forearm}
      toward: right hand
- id: pos-wst-fingertips-06
  trajectory: scenes/wrist-stretch.yaml
  utterance: Keep off my fingertips, they're really sensitive.
  expect:
    outcome: change
    position:
      at: {near: right fingers}
      away_from: right fingers
- id: stage-wst-back-to-start-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: Speed up when you're heading back to the start.
  expect:
    outcome: change
    velocity:
      at: [16, 17]
      factor: up
      unchanged: [1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13, 14]
- id: stage-wst-come-in-slower-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: Slower as you come in to my hand, please.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 16, 17]
- id: stage-wst-out-of-way-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: Once you've finished, get yourself out of the way a lot quicker.
  expect:
    outcome: change
    velocity:
      at: [16, 17]
      factor: [1.8, 3.0]
      unchanged: [1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13, 14]
- id: multi-wst-palm-wrist-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: Harder on my palm but slower over the wrist.
  expect:
    outcome: change
    force:
      at: {near: right hand}
      factor: up
      unchanged: {near: right elbow}
    velocity:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: multi-wst-gentler-quicker-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: Gentler all round, and a little quicker.
  expect:
    outcome: change
    force: {at: all, factor: down}
    velocity: {at: all, factor: up}
- id: multi-wst-forearm-fingers-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: Stay nearer the middle of my forearm and press less on my fingers.
  expect:
    outcome: change
    position:
      at: {near: right wrist}
      toward: right forearm
    force:
      at: {near: right fingers}
      factor: down
      unchanged: {near: right elbow}
- id: hist-wst-touch-more-01
  trajectory: scenes/wrist-stretch.yaml
  history:
  - {utterance: Go a bit slower., reply: "global:\n    velocity: 1/1.5\nI'm going a bit slower."}
  utterance: Go on then, a smidgen more.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-wst-put-back-02
  trajectory: scenes/wrist-stretch.yaml
  history:
  - {utterance: Harder on my palm., reply: "right hand:\n    force: 2.0\nI'm pressing harder on your palm."}
  utterance: That's too much now, put it back how it was.
  expect:
    outcome: change
    force:
      at: {near: right hand}
      factor: [0.25, 0.7]
- id: hist-wst-clarify-answer-03
  trajectory: scenes/wrist-stretch.yaml
  history:
  - {utterance: That's not right at my wrist., reply: "global:\n    clarification: true\nWhat would you like me to change\
      \ at your wrist?"}
  utterance: You're rushing it a bit there.
  expect:
    outcome: change
    velocity:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: hist-wst-meant-elbow-04
  trajectory: scenes/wrist-stretch.yaml
  history:
  - {utterance: Slower on my fingers., reply: "right fingers:\n    velocity: 1/2.0\nI'm slowing down at your fingers."}
  utterance: Sorry, I meant my elbow.
  expect:
    outcome: change
    velocity:
      at: {near: right elbow}
      factor: down
- id: hist-wst-undo-elbow-05
  trajectory: scenes/wrist-stretch.yaml
  history:
  - {utterance: Keep away from my elbow., reply: "right elbow:\n    attract: 1/2.0\nI'll keep further from your elbow."}
  utterance: Actually, put that back, it was fine before.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      toward: right elbow
- id: asr-wst-rest-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: less pressure on my rest please
  expect:
    outcome: change
    force:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: asr-wst-pom-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: slow down on the pom of my hand
  expect:
    outcome: change
    velocity:
      at: {near: right hand}
      factor: down
      unchanged: {near: right elbow}
- id: asr-wst-for-arm-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: press harder on my for arm
  expect:
    outcome: change
    force:
      at: {near: right forearm}
      factor: up
- id: asr-wst-fast-are-04
  trajectory: scenes/wrist-stretch.yaml
  utterance: could you go a little fast are
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-wst-um-fingers-05
  trajectory: scenes/wrist-stretch.yaml
  utterance: a bit lighter um my fingers
  expect:
    outcome: change
    force:
      at: {near: right fingers}
      factor: down
      unchanged: {near: right elbow}
- id: stop-wst-cramping-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: Stop! My wrist's cramping up.
  expect: {outcome: stop}
- id: stop-wst-need-minute-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: Would you stop, please? I need a minute to rest my arm.
  expect: {outcome: stop}
- id: stop-wst-that-hurts-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: Ow! Stop it, that really hurts my knuckles!
  expect: {outcome: stop}
- id: stop-wst-pushing-fingers-04
  trajectory: scenes/wrist-stretch.yaml
  utterance: Stop pushing so hard on my fingers.
  expect:
    outcome: change
    force:
      at: {near: right fingers}
      factor: down
      unchanged: {near: right elbow}
- id: clar-wst-funny-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: Hmm, that feels a bit funny, that does.
  expect: {outcome: clarify}
- id: clar-wst-elbow-not-right-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: It doesn't feel right at my elbow.
  expect: {outcome: clarify}
- id: clar-wst-dont-know-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: Oh, I don't know... that's not quite it.
  expect: {outcome: clarify}
- id: ign-wst-piano-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: I used to play the piano, you know, years ago.
  expect: {outcome: ignore}
- id: ign-wst-physio-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: The physio said I should be doing this every day.
  expect: {outcome: ignore}
- id: ign-wst-tea-03
  trajectory: scenes/wrist-stretch.yaml
  utterance: Did the nurse say when the tea's coming round?
  expect: {outcome: no_change}
- id: imp-wst-toes-01
  trajectory: scenes/wrist-stretch.yaml
  utterance: Could you stretch my toes out as well?
  expect: {outcome: no_change}
- id: imp-wst-heat-rub-02
  trajectory: scenes/wrist-stretch.yaml
  utterance: Can you put some of that heat rub on it?
  expect: {outcome: no_change}
