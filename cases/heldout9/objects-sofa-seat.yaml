# cases/heldout9: held-back set, never tune on it (see README.md)
cases:
- id: obj-sofa-vel-01
  trajectory: scenes/sofa-seat.yaml
  utterance: You're dawdling, could you roll it along a bit faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-sofa-vel-02
  trajectory: scenes/sofa-seat.yaml
  utterance: That's far too fast, it's making me dizzy watching it.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-sofa-vel-03
  trajectory: scenes/sofa-seat.yaml
  utterance: Take your time going past my reading glasses, I don't want them flicked off.
  expect:
    outcome: change
    velocity:
      at:
        near: reading glasses
      factor: down
      unchanged: &id004
      - 3
      - 4
      - 5
      - 6
      - 12
      - 13
- id: obj-sofa-vel-04
  trajectory: scenes/sofa-seat.yaml
  utterance: You can go twice as quick down the gap between the cushions.
  expect:
    outcome: change
    velocity:
      at:
        near: cushion gap
      factor: up
      unchanged: &id001
      - 3
      - 9
      - 10
      - 11
      - 12
- id: obj-sofa-frc-01
  trajectory: scenes/sofa-seat.yaml
  utterance: Push down a bit harder, the dog hair isn't coming up.
  expect:
    outcome: change
    force:
      at: &id002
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
      factor:
      - 1.05
      - 1.6
- id: obj-sofa-frc-02
  trajectory: scenes/sofa-seat.yaml
  utterance: Go really light on the arm rest, the fabric's worn thin.
  expect:
    outcome: change
    force:
      at:
        near: armrest
      factor: down
      unchanged: &id003
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: obj-sofa-frc-03
  trajectory: scenes/sofa-seat.yaml
  utterance: Give the cushion gap a good firm press, crumbs get stuck in there.
  expect:
    outcome: change
    force:
      at:
        near: cushion gap
      factor: up
      unchanged: *id001
- id: obj-sofa-frc-04
  trajectory: scenes/sofa-seat.yaml
  utterance: Could you use about twenty percent less pressure overall?
  expect:
    outcome: change
    force:
      at: *id002
      factor:
      - 0.77
      - 0.87
- id: obj-sofa-pos-01
  trajectory: scenes/sofa-seat.yaml
  utterance: Go right up to the remote, there's loads of fluff round it.
  expect:
    outcome: change
    position:
      at:
        near: TV remote
      toward: TV remote
- id: obj-sofa-pos-02
  trajectory: scenes/sofa-seat.yaml
  utterance: Mind my specs, don't go so near them.
  expect:
    outcome: change
    position:
      at:
        near: reading glasses
      away_from: reading glasses
- id: obj-sofa-pos-03
  trajectory: scenes/sofa-seat.yaml
  utterance: Hug the armrest a bit more closely.
  expect:
    outcome: change
    position:
      at:
        near: armrest
      toward: armrest
- id: obj-sofa-pos-04
  trajectory: scenes/sofa-seat.yaml
  utterance: Can you do it all a little further to the left?
  expect:
    outcome: change
    position:
      at: *id002
      direction: left
- id: obj-sofa-pos-05
  trajectory: scenes/sofa-seat.yaml
  utterance: Reach further forward, towards the back of the seat, you're leaving a strip.
  expect:
    outcome: change
    position:
      at: *id002
      direction: forward
- id: obj-sofa-stage-01
  trajectory: scenes/sofa-seat.yaml
  utterance: Nice and slowly when you're coming down onto the sofa, please.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id002
- id: obj-sofa-stage-02
  trajectory: scenes/sofa-seat.yaml
  utterance: Once you're done you can zip off quicker than that.
  expect:
    outcome: change
    velocity:
      at:
      - 14
      - 15
      factor: up
      unchanged: *id002
- id: obj-sofa-multi-01
  trajectory: scenes/sofa-seat.yaml
  utterance: A good bit firmer and a touch slower, that should shift the fluff.
  expect:
    outcome: change
    force:
      at: *id002
      factor:
      - 1.6
      - 3.0
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-sofa-multi-02
  trajectory: scenes/sofa-seat.yaml
  utterance: Go lighter on the armrest and stay away from the telly remote.
  expect:
    outcome: change
    force:
      at:
        near: armrest
      factor: down
      unchanged: *id003
    position:
      at:
        near: TV remote
      away_from: TV remote
- id: obj-sofa-multi-03
  trajectory: scenes/sofa-seat.yaml
  utterance: Quicker overall, but slow right down near my glasses.
  expect:
    outcome: change
    velocity:
      at:
      - 3
      - 4
      - 5
      - 6
      - 13
      factor: up
- id: obj-sofa-hist-01
  trajectory: scenes/sofa-seat.yaml
  history:
  - utterance: Press a little harder.
    reply: "global:\n    force: 1.3\nI'm pressing a little harder."
  utterance: Yes, a fair bit more than that.
  expect:
    outcome: change
    force:
      at: *id002
      factor: up
- id: obj-sofa-hist-02
  trajectory: scenes/sofa-seat.yaml
  history:
  - utterance: Speed it up.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Forget that last one, it was better before.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-sofa-hist-03
  trajectory: scenes/sofa-seat.yaml
  history:
  - utterance: It's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  - utterance: It's pressing too hard.
    reply: "global:\n    clarification: true\nWhere is it pressing too hard?"
  utterance: Well, mostly round where the remote is.
  expect:
    outcome: change
    force:
      at:
        near: TV remote
      factor: down
      unchanged:
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
- id: obj-sofa-hist-04
  trajectory: scenes/sofa-seat.yaml
  history:
  - utterance: I don't like how that feels.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Oh, it's the pressure, it's digging into the cushion.
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
- id: obj-sofa-asr-01
  trajectory: scenes/sofa-seat.yaml
  utterance: slow her near the reading glass is
  expect:
    outcome: change
    velocity:
      at:
        near: reading glasses
      factor: down
      unchanged: *id004
- id: obj-sofa-asr-02
  trajectory: scenes/sofa-seat.yaml
  utterance: press harder in the cushion cap
  expect:
    outcome: change
    force:
      at:
        near: cushion gap
      factor: up
      unchanged: *id001
- id: obj-sofa-asr-03
  trajectory: scenes/sofa-seat.yaml
  utterance: to rough on the arm breast
  expect:
    outcome: change
    force:
      at:
        near: armrest
      factor: down
      unchanged: *id003
- id: obj-sofa-stop-01
  trajectory: scenes/sofa-seat.yaml
  utterance: Stop! The cat's jumped up.
  expect:
    outcome: stop
- id: obj-sofa-stop-02
  trajectory: scenes/sofa-seat.yaml
  utterance: Stop that now, please.
  expect:
    outcome: stop
- id: obj-sofa-stop-03
  trajectory: scenes/sofa-seat.yaml
  utterance: Hang on, stop, my glasses are about to go.
  expect:
    outcome: stop
- id: obj-sofa-stop-04
  trajectory: scenes/sofa-seat.yaml
  utterance: Just stop for now, thanks.
  expect:
    outcome: stop
- id: obj-sofa-stop-05
  trajectory: scenes/sofa-seat.yaml
  utterance: Stop the roller, someone's at the door.
  expect:
    outcome: stop
- id: obj-sofa-stop-06
  trajectory: scenes/sofa-seat.yaml
  utterance: No no no, stop it, it is catching on the throw.
  expect:
    outcome: stop
- id: obj-sofa-stop-07
  trajectory: scenes/sofa-seat.yaml
  utterance: Stop pressing so hard into the seat.
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
- id: obj-sofa-stop-08
  trajectory: scenes/sofa-seat.yaml
  utterance: Don't stop, you're doing a grand job.
  expect:
    outcome: ignore
- id: obj-sofa-clar-01
  trajectory: scenes/sofa-seat.yaml
  utterance: Eh, I'm not so sure about that.
  expect:
    outcome: clarify
- id: obj-sofa-clar-02
  trajectory: scenes/sofa-seat.yaml
  utterance: The bit by the armrest doesn't seem right to me.
  expect:
    outcome: clarify
- id: obj-sofa-ign-01
  trajectory: scenes/sofa-seat.yaml
  utterance: This sofa's older than my son, you know.
  expect:
    outcome: ignore
- id: obj-sofa-ign-02
  trajectory: scenes/sofa-seat.yaml
  utterance: What time does the football start tonight?
  expect:
    outcome: ignore
- id: obj-sofa-imp-01
  trajectory: scenes/sofa-seat.yaml
  utterance: Could you fluff up the cushions on the other settee as well?
  expect:
    outcome: no_change
- id: obj-sofa-imp-02
  trajectory: scenes/sofa-seat.yaml
  utterance: Be gentle around the cat's toy mouse.
  expect:
    outcome: no_change
