# cases/heldout12: held-back set, never tune on it (see README.md)
cases:
- id: vel-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: Could you slow down a bit, love? There's no rush.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.6, 0.95]}
- id: vel-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: Goodness, you're going at a right old lick, ease up.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: Honestly you can get a move on, my programme starts in ten minutes.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-cream-04
  trajectory: scenes/elbow-cream.yaml
  utterance: Go slower when you're rubbing round my left elbow.
  expect:
    outcome: change
    velocity: {at: {near: left elbow}, factor: down, unchanged: [9, 15, 16, 17, 18, 19, 23, 21]}
- id: vel-cream-05
  trajectory: scenes/elbow-cream.yaml
  utterance: Twice as quick on the forearms, please, they don't need as much.
  expect:
    outcome: change
    velocity: {at: [8, 10, 20, 22], factor: [1.6, 2.2], unchanged: [1, 13, 26]}
- id: vel-cream-06
  trajectory: scenes/elbow-cream.yaml
  utterance: It's a touch on the slow side. Maybe ten percent quicker?
  expect:
    outcome: change
    velocity: {at: all, factor: [1.07, 1.13]}
- id: vel-cream-07
  trajectory: scenes/elbow-cream.yaml
  utterance: Could you take it slowly with her, her skin tears ever so easily.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: frc-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: Ooh, that's too hard on my left elbow, I've got arthritis in that one.
  expect:
    outcome: change
    force: {at: {near: left elbow}, factor: down, unchanged: [9, 15, 16, 17, 18, 19, 23, 21]}
- id: frc-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: You can press a bit firmer, dear, I can hardly feel it.
  expect:
    outcome: change
    force: {at: all, factor: [1.05, 2.2]}
- id: frc-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: Lighter on my wrists, they're ever so tender.
  expect:
    outcome: change
    force: {at: [9, 21], factor: down, unchanged: [3, 4, 5, 6, 7, 11, 15, 16, 17, 18, 19, 23]}
- id: frc-cream-04
  trajectory: scenes/elbow-cream.yaml
  utterance: Give it a bit more welly on my right elbow, the skin's really dry and rough there.
  expect:
    outcome: change
    force: {at: {near: right elbow}, factor: up, unchanged: [3, 4, 5, 6, 7, 11, 9, 21]}
- id: frc-cream-05
  trajectory: scenes/elbow-cream.yaml
  utterance: Not so heavy-handed, if you don't mind.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-cream-06
  trajectory: scenes/elbow-cream.yaml
  utterance: Could you halve how hard you're pressing?
  expect:
    outcome: change
    force: {at: all, factor: [0.47, 0.53]}
- id: frc-cream-07
  trajectory: scenes/elbow-cream.yaml
  utterance: Much firmer on the elbows, really work it in.
  expect:
    outcome: change
    force: {at: [3, 4, 5, 6, 7, 11, 15, 16, 17, 18, 19, 23], factor: [1.6, 3.0], unchanged: [9, 21]}
- id: pos-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: Could you go further up my left arm, past the elbow a bit?
  expect:
    outcome: change
    position: {at: {near: left elbow}, toward: left upper arm}
- id: pos-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: Keep off my right wrist, I've got a nasty bruise there.
  expect:
    outcome: change
    position: {at: {near: right wrist}, away_from: right wrist}
- id: pos-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: Get in closer to the elbow on my right arm, you keep missing the bony bit.
  expect:
    outcome: change
    position: {at: {near: right elbow}, toward: right elbow}
- id: pos-cream-04
  trajectory: scenes/elbow-cream.yaml
  utterance: Don't go so far down towards my left wrist.
  expect:
    outcome: change
    position: {at: {near: left wrist}, away_from: left wrist}
- id: pos-cream-05
  trajectory: scenes/elbow-cream.yaml
  utterance: A little lower down my left forearm, nearer the wrist.
  expect:
    outcome: change
    position: {at: {near: left forearm}, toward: left wrist}
- id: stage-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: Can you speed up when you're swinging back away from me at the end?
  expect:
    outcome: change
    velocity: {at: [25, 26], factor: up, unchanged: [3, 4, 5, 6, 7, 11, 15, 16, 17, 18, 19, 23]}
- id: stage-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: Slower on the way in, please, it makes me jumpy when you come at me quickly.
  expect:
    outcome: change
    velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 11, 15, 16, 17, 18, 19, 23]}
- id: stage-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: When you're crossing over to my other arm you can go quicker.
  expect:
    outcome: change
    velocity: {at: [13], factor: up, unchanged: [3, 4, 5, 6, 7, 11, 15, 16, 17, 18, 19, 23]}
- id: multi-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: Slower, and a bit gentler too, please.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: [0.6, 0.95]}
- id: multi-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: Go faster overall, but softer round my left wrist.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
- id: multi-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: Press harder on my right elbow and keep well away from my right wrist.
  expect:
    outcome: change
    force: {at: {near: right elbow}, factor: up, unchanged: [3, 4, 5, 6, 7, 11, 21]}
    position: {at: {near: right wrist}, away_from: right wrist}
- id: multi-cream-04
  trajectory: scenes/elbow-cream.yaml
  utterance: Could you slow right down on my left forearm and not press so much there?
  expect:
    outcome: change
    velocity: {at: {near: left forearm}, factor: down, unchanged: {near: right forearm}}
    force: {at: {near: left forearm}, factor: down, unchanged: {near: right forearm}}
- id: hist-cream-01
  trajectory: scenes/elbow-cream.yaml
  history:
  - utterance: A bit quicker, please.
    reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
  utterance: Go on then, a touch more.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.8]}
- id: hist-cream-02
  trajectory: scenes/elbow-cream.yaml
  history:
  - utterance: Press harder on my left elbow.
    reply: "left elbow:\n    force: 2.0\nI'm pressing harder on your left elbow."
  utterance: Oh no, that's worse, put it back how it was.
  expect:
    outcome: change
    force: {at: {near: left elbow}, factor: down, unchanged: [9, 15, 16, 17, 18, 19, 23, 21]}
- id: hist-cream-03
  trajectory: scenes/elbow-cream.yaml
  history:
  - utterance: Hmm, I'm not sure about that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's dragging on my skin, it's too heavy.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-cream-04
  trajectory: scenes/elbow-cream.yaml
  history:
  - utterance: Gentler on my elbow.
    reply: "left elbow:\n    force: 1/2.0\nI'm being gentler on your left elbow."
  utterance: No, the other one, my right.
  expect:
    outcome: change
    force: {at: {near: right elbow}, factor: down}
- id: hist-cream-05
  trajectory: scenes/elbow-cream.yaml
  history:
  - utterance: Slow down on my wrists.
    reply: "left wrist:\n    velocity: 1/2.0\nright wrist:\n    velocity: 1/2.0\nI'm slowing down at your\
      \ wrists."
  utterance: Mm, that's a little too slow now, speed it up a touch.
  expect:
    outcome: change
    velocity: {at: [9, 21], factor: up, unchanged: [3, 4, 5, 6, 7, 11, 15, 16, 17, 18, 19, 23]}
- id: asr-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: slow were on my left el bow please
  expect:
    outcome: change
    velocity: {at: {near: left elbow}, factor: down, unchanged: [9, 15, 16, 17, 18, 19, 23, 21]}
- id: asr-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: less pleasure on my right wrist please
  expect:
    outcome: change
    force: {at: {near: right wrist}, factor: down, unchanged: [15, 16, 17, 18, 19, 23]}
- id: asr-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: could you go a little fast or please
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.6]}
- id: asr-cream-04
  trajectory: scenes/elbow-cream.yaml
  utterance: be jen tler on my left four arm
  expect:
    outcome: change
    force: {at: {near: left forearm}, factor: down, unchanged: {near: right forearm}}
- id: stop-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: Stop! That stings.
  expect:
    outcome: stop
- id: stop-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: Oh, stop a minute, please, I need to sneeze.
  expect:
    outcome: stop
- id: stop-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: Okay, you can stop now, that's plenty.
  expect:
    outcome: stop
- id: stop-cream-04
  trajectory: scenes/elbow-cream.yaml
  utterance: Stop rubbing so hard on my left elbow.
  expect:
    outcome: change
    force: {at: {near: left elbow}, factor: down, unchanged: [9, 15, 16, 17, 18, 19, 23, 21]}
- id: stop-cream-05
  trajectory: scenes/elbow-cream.yaml
  utterance: Don't stop, that's really soothing.
  expect:
    outcome: ignore
- id: stop-cream-06
  trajectory: scenes/elbow-cream.yaml
  utterance: Stop dithering about and get on with it.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: clar-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: Hmm, no, that's not how I like it done.
  expect:
    outcome: clarify
- id: clar-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: Something's not right with my right elbow.
  expect:
    outcome: clarify
- id: clar-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: Ooh. I don't know about that.
  expect:
    outcome: clarify
- id: ign-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: My granddaughter bought me this cream for Christmas, it smells of lavender.
  expect:
    outcome: ignore
- id: ign-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: Are the nurses coming round with the tea trolley soon?
  expect:
    outcome: no_change
- id: ign-cream-03
  trajectory: scenes/elbow-cream.yaml
  utterance: My hands have been so dry since they put the heating on.
  expect:
    outcome: ignore
- id: imp-cream-01
  trajectory: scenes/elbow-cream.yaml
  utterance: Could you do my knees after, they're ever so dry as well?
  expect:
    outcome: no_change
- id: imp-cream-02
  trajectory: scenes/elbow-cream.yaml
  utterance: Can you warm the cream up first, it's freezing.
  expect:
    outcome: no_change
