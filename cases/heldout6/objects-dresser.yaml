# cases/heldout6: held-back set, never tune on it (see README.md)
cases:
- id: obj-drs-vel-01
  trajectory: scenes/dresser.yaml
  utterance: Quicker, please, I want to get to bed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-drs-vel-02
  trajectory: scenes/dresser.yaml
  utterance: Nice and slowly past the photo frame, it was my late husband's.
  expect:
    outcome: change
    velocity:
      at:
        near: photo frame
      factor: down
      unchanged:
        near: hairbrush
- id: obj-drs-vel-03
  trajectory: scenes/dresser.yaml
  utterance: Just a smidge faster by the jewellery box.
  expect:
    outcome: change
    velocity:
      at:
        near: jewellery box
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: bedside lamp
- id: obj-drs-vel-04
  trajectory: scenes/dresser.yaml
  utterance: You're crawling. Triple the speed.
  expect:
    outcome: change
    velocity:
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
      - 12
      - 13
      - 14
      factor:
      - 2.85
      - 3.1
- id: obj-drs-frc-01
  trajectory: scenes/dresser.yaml
  utterance: Lighter round the lamp base, it wobbles.
  expect:
    outcome: change
    force:
      at:
        near: bedside lamp
      factor: down
      unchanged:
        near: jewellery box
- id: obj-drs-frc-02
  trajectory: scenes/dresser.yaml
  utterance: You could press a fair bit harder, there's dust ground into the grain.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-drs-frc-03
  trajectory: scenes/dresser.yaml
  utterance: Use half the pressure on that wood, please.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.48
      - 0.52
- id: obj-drs-frc-04
  trajectory: scenes/dresser.yaml
  utterance: Firmer by the hairbrush, there's hair stuck to the wood.
  expect:
    outcome: change
    force:
      at:
        near: hairbrush
      factor: up
      unchanged:
        near: photo frame
- id: obj-drs-pos-01
  trajectory: scenes/dresser.yaml
  utterance: Come in closer to the jewellery box, you're leaving a ring of dust.
  expect:
    outcome: change
    position:
      at:
        near: jewellery box
      toward: jewellery box
- id: obj-drs-pos-02
  trajectory: scenes/dresser.yaml
  utterance: Steer clear of the photo frame.
  expect:
    outcome: change
    position:
      at:
        near: photo frame
      away_from: photo frame
- id: obj-drs-pos-03
  trajectory: scenes/dresser.yaml
  utterance: Move forward a bit, you're only doing the edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-drs-pos-04
  trajectory: scenes/dresser.yaml
  utterance: Further over to my left, please.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-drs-pos-05
  trajectory: scenes/dresser.yaml
  utterance: Not so close to the bedside lamp, love.
  expect:
    outcome: change
    position:
      at:
        near: bedside lamp
      away_from: bedside lamp
- id: obj-drs-stage-01
  trajectory: scenes/dresser.yaml
  utterance: Speed up on the way over, it takes ages to get started.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged: *id001
- id: obj-drs-stage-02
  trajectory: scenes/dresser.yaml
  utterance: When you move off at the end, go slower.
  expect:
    outcome: change
    velocity:
      at:
      - 15
      - 16
      factor: down
      unchanged: *id001
- id: obj-drs-multi-01
  trajectory: scenes/dresser.yaml
  utterance: Slow down and press a bit less everywhere.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-drs-multi-02
  trajectory: scenes/dresser.yaml
  utterance: Softer by the photo frame, and keep more away from it too.
  expect:
    outcome: change
    force:
      at:
        near: photo frame
      factor: down
      unchanged:
        near: hairbrush
    position:
      at:
        near: photo frame
      away_from: photo frame
- id: obj-drs-multi-03
  trajectory: scenes/dresser.yaml
  utterance: Go faster near the hairbrush and move a touch to the right.
  expect:
    outcome: change
    velocity:
      at:
        near: hairbrush
      factor: up
      unchanged:
        near: photo frame
    position:
      at: all
      direction: right
- id: obj-drs-hist-01
  trajectory: scenes/dresser.yaml
  history:
  - utterance: Gentler by the jewellery box.
    reply: "jewellery box:\n    force: 1/2.0\nI'm being gentler by the jewellery box."
  utterance: Even gentler, it's an antique.
  expect:
    outcome: change
    force:
      at:
        near: jewellery box
      factor: down
      unchanged:
        near: bedside lamp
- id: obj-drs-hist-02
  trajectory: scenes/dresser.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Ooh, too much, undo that one.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-drs-hist-03
  trajectory: scenes/dresser.yaml
  history:
  - utterance: Something's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's just too rough on the wood.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-drs-hist-04
  trajectory: scenes/dresser.yaml
  history:
  - utterance: Move closer to the hairbrush.
    reply: "hairbrush:\n    attract: 2.0\nI'm moving closer to the hairbrush."
  utterance: No, I meant the photo frame.
  expect:
    outcome: change
    position:
      at:
        near: photo frame
      toward: photo frame
- id: obj-drs-asr-01
  trajectory: scenes/dresser.yaml
  utterance: slow her near the jury box
  expect:
    outcome: change
    velocity:
      at:
        near: jewellery box
      factor: down
      unchanged:
        near: bedside lamp
- id: obj-drs-asr-02
  trajectory: scenes/dresser.yaml
  utterance: more gentle buy the lamp
  expect:
    outcome: change
    force:
      at:
        near: bedside lamp
      factor: down
      unchanged:
        near: jewellery box
- id: obj-drs-asr-03
  trajectory: scenes/dresser.yaml
  utterance: keep away from the for to frame
  expect:
    outcome: change
    position:
      at:
        near: photo frame
      away_from: photo frame
- id: obj-drs-asr-04
  trajectory: scenes/dresser.yaml
  utterance: press harder on the hair rush
  expect:
    outcome: change
    force:
      at:
        near: hairbrush
      factor: up
      unchanged:
        near: photo frame
- id: obj-drs-stop-01
  trajectory: scenes/dresser.yaml
  utterance: Stop, there's a necklace caught on you.
  expect:
    outcome: stop
- id: obj-drs-stop-02
  trajectory: scenes/dresser.yaml
  utterance: Right, that'll do. Stop.
  expect:
    outcome: stop
- id: obj-drs-stop-03
  trajectory: scenes/dresser.yaml
  utterance: no stop stop stop please
  expect:
    outcome: stop
- id: obj-drs-stop-04
  trajectory: scenes/dresser.yaml
  utterance: Stop rushing past the lamp.
  expect:
    outcome: change
    velocity:
      at:
        near: bedside lamp
      factor: down
      unchanged:
        near: jewellery box
- id: obj-drs-clar-01
  trajectory: scenes/dresser.yaml
  utterance: Ooh, I'm not sure about that.
  expect:
    outcome: clarify
- id: obj-drs-clar-02
  trajectory: scenes/dresser.yaml
  utterance: That doesn't look right near the hairbrush.
  expect:
    outcome: clarify
- id: obj-drs-ign-01
  trajectory: scenes/dresser.yaml
  utterance: I keep meaning to dust in here myself.
  expect:
    outcome: ignore
- id: obj-drs-imp-01
  trajectory: scenes/dresser.yaml
  utterance: Be careful of the perfume bottle.
  expect:
    outcome: no_change
- id: obj-drs-imp-02
  trajectory: scenes/dresser.yaml
  utterance: Can you open the top drawer for me while you're there?
  expect:
    outcome: no_change
