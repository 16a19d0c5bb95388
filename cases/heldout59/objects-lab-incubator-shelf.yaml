# cases/heldout59: held-back set, never tune on it (see README.md)
cases:
- id: obj-inc-vel-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Could you go a touch quicker? We've got three more of these to do before lunch.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-inc-vel-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Take it slower around the culture flasks, they're due to be split tomorrow.
  expect:
    outcome: change
    velocity:
      at:
        near: culture flasks
      factor: down
      unchanged:
        near: water tray
- id: obj-inc-vel-03
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Honestly this is painfully slow, you can go a lot faster than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-inc-vel-04
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: There's nothing fragile over by the water tray, so you can speed up a bit there.
  expect:
    outcome: change
    velocity:
      at:
        near: water tray
      factor: up
      unchanged:
        near: petri dishes
- id: obj-inc-frc-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: You're bearing down really hard on that shelf, ease right off.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.6]
- id: obj-inc-frc-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Give it a bit more elbow grease by the tube rack, there's dried medium stuck there.
  expect:
    outcome: change
    force:
      at:
        near: tube rack
      factor: up
      unchanged:
        near: culture flasks
- id: obj-inc-frc-03
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Lighter touch near the petri dishes please, I don't want the lids knocked off.
  expect:
    outcome: change
    force:
      at:
        near: petri dishes
      factor: down
      unchanged:
        near: water tray
- id: obj-inc-pos-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Get in a bit closer to the temperature probe, gunk always collects round the base of it.
  expect:
    outcome: change
    position:
      at:
        near: temperature probe
      toward: temperature probe
- id: obj-inc-pos-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Don't go so near the flasks, if one tips over we lose a week's work.
  expect:
    outcome: change
    position:
      at:
        near: culture flasks
      away_from: culture flasks
- id: obj-inc-pos-03
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Shift over to the left a little, you're missing a strip down that side.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-inc-pos-04
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Go a bit further forward with each pass, you're not getting right to the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-inc-pos-05
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Come back towards me by a centimetre or two.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-inc-pos-06
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Keep well clear of the door seal, the rubber's already perished.
  expect:
    outcome: change
    position:
      at:
        near: door seal
      away_from: door seal
- id: obj-inc-stage-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: On your way out of the incubator you can speed up, there's nothing to hit.
  expect:
    outcome: change
    velocity:
      at: [24]
      factor: up
      unchanged: &id001 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]
- id: obj-inc-stage-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: When you're first moving in, before you touch the shelf, take it slower.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: *id001
- id: obj-inc-multi-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Slow down by half and press a little firmer.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.56]
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-inc-multi-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Go quicker overall but be really soft near the petri dishes.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: petri dishes
      factor: down
      unchanged:
        near: water tray
- id: obj-inc-multi-03
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: A little more to the right, and don't be so heavy-handed.
  expect:
    outcome: change
    position:
      at: all
      direction: right
    force:
      at: all
      factor: down
- id: obj-inc-hist-01
  trajectory: scenes/lab-incubator-shelf.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Still too quick for me, bring it down some more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-inc-hist-02
  trajectory: scenes/lab-incubator-shelf.yaml
  history:
  - utterance: Press harder near the tube rack.
    reply: "tube rack:\n    force: 2.0\nI'm pressing harder by the tube rack."
  utterance: On second thoughts, undo that one.
  expect:
    outcome: change
    force:
      at:
        near: tube rack
      factor: down
      unchanged:
        near: culture flasks
- id: obj-inc-hist-03
  trajectory: scenes/lab-incubator-shelf.yaml
  history:
  - utterance: Move closer to the media bottles.
    reply: "media bottles:\n    attract: 2.0\nI'm moving closer to the media bottles."
  utterance: Wrong way, I meant further from them.
  expect:
    outcome: change
    position:
      at:
        near: media bottles
      away_from: media bottles
- id: obj-inc-hist-04
  trajectory: scenes/lab-incubator-shelf.yaml
  history:
  - utterance: That's not quite right near the water tray.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the water tray?"
  utterance: Slow down there, it slops over the side.
  expect:
    outcome: change
    velocity:
      at:
        near: water tray
      factor: down
      unchanged:
        near: petri dishes
- id: obj-inc-asr-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: go slow or near the cultural flasks
  expect:
    outcome: change
    velocity:
      at:
        near: culture flasks
      factor: down
      unchanged:
        near: tube rack
- id: obj-inc-asr-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: press a bit hard are by the water tray
  expect:
    outcome: change
    force:
      at:
        near: water tray
      factor: up
      unchanged:
        near: petri dishes
- id: obj-inc-asr-03
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: keep away from the pet tree dishes
  expect:
    outcome: change
    position:
      at:
        near: petri dishes
      away_from: petri dishes
- id: obj-inc-asr-04
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: be jen tler round the media bottle
  expect:
    outcome: change
    force:
      at:
        near: media bottles
      factor: down
      unchanged:
        near: culture flasks
- id: obj-inc-stop-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Stop! The lid's come off one of the flasks.
  expect:
    outcome: stop
- id: obj-inc-stop-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Right, you can stop now, that's clean enough.
  expect:
    outcome: stop
- id: obj-inc-stop-03
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Stop rushing past the tube rack, you'll send the tubes flying.
  expect:
    outcome: change
    velocity:
      at:
        near: tube rack
      factor: down
      unchanged:
        near: culture flasks
- id: obj-inc-clar-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Hmm. That's not really how we do it in this lab.
  expect:
    outcome: clarify
- id: obj-inc-clar-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Something's off around the temperature probe.
  expect:
    outcome: clarify
- id: obj-inc-clar-03
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: I'm not sure about this, can you do it another way?
  expect:
    outcome: clarify
- id: obj-inc-ign-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Sorry, I was talking to Priya about the rota.
  expect:
    outcome: ignore
- id: obj-inc-ign-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: These cell lines have been a nightmare all month.
  expect:
    outcome: ignore
- id: obj-inc-imp-01
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Keep your distance from the shaking platform.
  expect:
    outcome: no_change
- id: obj-inc-imp-02
  trajectory: scenes/lab-incubator-shelf.yaml
  utterance: Press lighter near the microscope slides.
  expect:
    outcome: no_change
