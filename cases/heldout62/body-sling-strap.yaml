# cases/heldout62: held-back set, never tune on it (see README.md)
cases:
- id: vel-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: Could you take it a wee bit slower, love?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: Crack on a bit quicker, pet, I won't break.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: Go easy on the speed round my wrist, it's the broken one.
  expect:
    outcome: change
    velocity:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: back of the neck
- id: vel-sl-04
  trajectory: scenes/sling-strap.yaml
  utterance: That's awfully quick up by my neck, slow right down there.
  expect:
    outcome: change
    velocity:
      at:
        near: back of the neck
      factor: down
      unchanged:
        near: right wrist
- id: vel-sl-05
  trajectory: scenes/sling-strap.yaml
  utterance: Could you go about fifty percent quicker?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
- id: frc-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: Press a bit firmer on the strap over my shoulder, it's not sitting down properly.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: right wrist
- id: frc-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: Ow, that's far too hard under my wrist.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: right shoulder
- id: frc-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: You're barely touching me, push a good bit harder than that.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.5, 3.0]
- id: frc-sl-04
  trajectory: scenes/sling-strap.yaml
  utterance: Lighter touch round the back of my neck please, it's sensitive there.
  expect:
    outcome: change
    force:
      at:
        near: back of the neck
      factor: down
      unchanged:
        near: right wrist
- id: frc-sl-05
  trajectory: scenes/sling-strap.yaml
  utterance: Halve the pressure everywhere.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: Come in closer to my elbow when you tuck it, it's not getting right into the pocket.
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      toward: right elbow
- id: pos-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: Keep off my right hand, the fingers are all swollen.
  expect:
    outcome: change
    position:
      at:
        closest: right hand
        count: 2
      away_from: right hand
- id: pos-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: Further up my arm with the cuff, it's sat too near my wrist.
  expect:
    outcome: change
    position:
      at:
        near: right wrist
      toward: right elbow
- id: pos-sl-04
  trajectory: scenes/sling-strap.yaml
  utterance: Shift the whole thing an inch or so to my left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-sl-05
  trajectory: scenes/sling-strap.yaml
  utterance: The pad wants to sit a touch higher on my shoulder.
  expect:
    outcome: change
    position:
      at:
        near: right shoulder
      direction: up
- id: pos-sl-06
  trajectory: scenes/sling-strap.yaml
  utterance: Not so close to the back of my neck, it's rubbing.
  expect:
    outcome: change
    position:
      at:
        near: back of the neck
      away_from: back of the neck
- id: stage-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: Take your time coming in, you make me jump.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: Once you've finished each bit, you can whizz back out of the way faster.
  expect:
    outcome: change
    velocity:
      at: [17]
      factor: up
      unchanged: *id001
- id: stage-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: Could you ease off the speed as you're backing away from me?
  expect:
    outcome: change
    velocity:
      at: [17]
      factor: down
      unchanged: *id001
- id: multi-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: Slower, and a bit softer on the pressing, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [0.55, 0.95]
- id: multi-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: Firmer at the wrist but go slower by my neck.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: up
      unchanged:
        near: back of the neck
    velocity:
      at:
        near: back of the neck
      factor: down
      unchanged:
        near: right wrist
- id: multi-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: Move a little to my right and don't press so hard overall.
  expect:
    outcome: change
    position:
      at: all
      direction: right
    force:
      at: all
      factor: down
- id: hist-sl-01
  trajectory: scenes/sling-strap.yaml
  history:
  - utterance: Slow down a touch.
    reply: "global:\n    velocity: 1/1.3\nI'm slowing down a little."
  utterance: Mm, a smidge more of that, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-sl-02
  trajectory: scenes/sling-strap.yaml
  history:
  - utterance: Press harder on my shoulder.
    reply: "right shoulder:\n    force: 2.0\nI'm pressing harder on your shoulder."
  utterance: Oops, sorry, I meant the elbow, not the shoulder.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: up
- id: hist-sl-03
  trajectory: scenes/sling-strap.yaml
  history:
  - utterance: Get closer to my elbow.
    reply: "right elbow:\n    attract: 2.0\nI'm moving closer to your elbow."
  utterance: Nope, that's worse, can you put it back the way you had it?
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      away_from: right elbow
- id: hist-sl-04
  trajectory: scenes/sling-strap.yaml
  history:
  - utterance: Hmm, that's not comfy at all.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's digging in under my wrist.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: right shoulder
- id: hist-sl-05
  trajectory: scenes/sling-strap.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Hmm, too much, drop it back a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.95]
- id: asr-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: slow were around the risk please
  expect:
    outcome: change
    velocity:
      at:
        near: right wrist
      factor: down
      unchanged:
        near: back of the neck
- id: asr-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: a bit jen tler on my soldier
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: right wrist
- id: asr-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: your pressing to hard on the back of my next
  expect:
    outcome: change
    force:
      at:
        near: back of the neck
      factor: down
      unchanged:
        near: right wrist
- id: asr-sl-04
  trajectory: scenes/sling-strap.yaml
  utterance: can you go fast or with it
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-sl-05
  trajectory: scenes/sling-strap.yaml
  utterance: closer to my el bow when you talk it in
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      toward: right elbow
- id: stop-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: Stop, stop, it's caught on my ear!
  expect:
    outcome: stop
- id: stop-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: Oh no, please stop right now.
  expect:
    outcome: stop
- id: stop-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: Right, that'll do, stop.
  expect:
    outcome: stop
- id: stop-sl-04
  trajectory: scenes/sling-strap.yaml
  utterance: Can you stop pushing so hard on my neck?
  expect:
    outcome: change
    force:
      at:
        near: back of the neck
      factor: down
      unchanged:
        near: right wrist
- id: clar-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: Ooh no, I don't like that one bit.
  expect:
    outcome: clarify
- id: clar-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: Hmm, my elbow's grumbling about something there.
  expect:
    outcome: clarify
- id: clar-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: Ooh, that feels a bit peculiar, that.
  expect:
    outcome: clarify
- id: ign-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: The physio said I'd be in this thing for six weeks.
  expect:
    outcome: ignore
- id: ign-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: My grandson signed the cast, look, he drew a dinosaur.
  expect:
    outcome: ignore
- id: ign-sl-03
  trajectory: scenes/sling-strap.yaml
  utterance: Is it nearly time for my lunch, do you know?
  expect:
    outcome: no_change
- id: imp-sl-01
  trajectory: scenes/sling-strap.yaml
  utterance: Can you loosen the buckle on my left knee brace while you're there?
  expect:
    outcome: no_change
- id: imp-sl-02
  trajectory: scenes/sling-strap.yaml
  utterance: Make the sling a bit less itchy, would you?
  expect:
    outcome: no_change
