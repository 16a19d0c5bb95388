# cases/heldout28: held-back set, never tune on it (see README.md)
cases:
- id: obj-cub-vel-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: You can whizz along a bit, the bell goes in ten minutes.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-cub-vel-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Slower, please, the little ones are watching how you do it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-cub-vel-03
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Go twice as fast as that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: obj-cub-vel-04
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Ever so slightly slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-cub-vel-05
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Take your time round the globe, it wobbles on its stand.
  expect:
    outcome: change
    velocity:
      at:
        near: globe
      factor: down
      unchanged:
        near: pencil pot
- id: obj-cub-frc-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: That's barely touching it, you need to actually press.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-cub-frc-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Much softer, it's only dust.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-cub-frc-03
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: A little firmer at the stapler end? There's glue dried on there.
  expect:
    outcome: change
    force:
      at:
        near: stapler
      factor: up
      unchanged:
        near: pencil pot
- id: obj-cub-pos-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Go nearer the book box, there's pencil shavings all round it.
  expect:
    outcome: change
    position:
      at:
        near: book box
      toward: book box
- id: obj-cub-pos-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Give the globe a wide berth.
  expect:
    outcome: change
    position:
      at:
        near: globe
      away_from: globe
- id: obj-cub-pos-03
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Scoot over to the right a bit.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-cub-pos-04
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Come back towards me a little, you're going off the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-cub-pos-05
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Don't crowd the pencil pot, it tips over if you look at it.
  expect:
    outcome: change
    position:
      at:
        near: pencil pot
      away_from: pencil pot
- id: obj-cub-stage-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Can you come in a lot more slowly at the start? It makes the children jump.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor:
      - 0.33
      - 0.56
      unchanged: &id001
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
      - 15
      - 16
      - 17
      - 18
      - 19
      - 20
      - 21
      - 22
      - 23
      - 24
      - 25
      - 26
- id: obj-cub-stage-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: On your way out you can speed up.
  expect:
    outcome: change
    velocity:
      at:
      - 27
      - 28
      factor: up
      unchanged: *id001
- id: obj-cub-multi-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Slower and much gentler.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-cub-multi-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Press harder by the stapler and stay clear of the globe.
  expect:
    outcome: change
    force:
      at:
        near: stapler
      factor: up
      unchanged:
        near: pencil pot
    position:
      at:
        near: globe
      away_from: globe
- id: obj-cub-multi-03
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Go a bit quicker and shift left slightly.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    position:
      at: all
      direction: left
- id: obj-cub-asr-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: slow her down please its to quick
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-cub-asr-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: stay away from the glove
  expect:
    outcome: change
    position:
      at:
        near: globe
      away_from: globe
- id: obj-cub-asr-03
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: press harder near the stable er
  expect:
    outcome: change
    force:
      at:
        near: stapler
      factor: up
      unchanged:
        near: pencil pot
- id: obj-cub-asr-04
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: closer to the book blocks
  expect:
    outcome: change
    position:
      at:
        near: book box
      toward: book box
- id: obj-cub-asr-05
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: less force a round the pencil pop
  expect:
    outcome: change
    force:
      at:
        near: pencil pot
      factor: down
      unchanged:
        near: globe
- id: obj-cub-stop-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Stop, a child's hand is in the way!
  expect:
    outcome: stop
- id: obj-cub-stop-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Okay, stop, that's enough for today.
  expect:
    outcome: stop
- id: obj-cub-stop-03
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Can you stop dragging it along so slowly?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-cub-stop-04
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Stop brushing so close to the stapler.
  expect:
    outcome: change
    position:
      at:
        near: stapler
      away_from: stapler
- id: obj-cub-clar-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Ooh, that doesn't look right to me at all.
  expect:
    outcome: clarify
- id: obj-cub-clar-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Something's off around the globe.
  expect:
    outcome: clarify
- id: obj-cub-ign-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Year Three have got their nativity rehearsal this afternoon.
  expect:
    outcome: ignore
- id: obj-cub-imp-01
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Can you dust the interactive whiteboard too?
  expect:
    outcome: no_change
- id: obj-cub-imp-02
  trajectory: scenes/classroom-cubby-top.yaml
  utterance: Go slower by the hamster cage.
  expect:
    outcome: no_change
- id: obj-cub-hist-01
  trajectory: scenes/classroom-cubby-top.yaml
  history:
  - utterance: Faster, please, we're running late.
    reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
  utterance: Go on, a touch quicker again.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-cub-hist-02
  trajectory: scenes/classroom-cubby-top.yaml
  history:
  - utterance: Move closer to the pencil pot.
    reply: "pencil pot:\n    attract: 2.0\nI'm moving closer to the pencil pot."
  utterance: Scrap that, it's knocking the pencils.
  expect:
    outcome: change
    position:
      at:
        near: pencil pot
      away_from: pencil pot
- id: obj-cub-hist-03
  trajectory: scenes/classroom-cubby-top.yaml
  history:
  - utterance: Not like that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's just going too fast for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-cub-hist-04
  trajectory: scenes/classroom-cubby-top.yaml
  history:
  - utterance: Gentler near the book box.
    reply: "book box:\n    force: 1/2.0\nI'll be gentler near the book box."
  utterance: Even gentler there, if you can.
  expect:
    outcome: change
    force:
      at:
        near: book box
      factor: down
      unchanged:
        near: pencil pot
- id: obj-cub-hist-05
  trajectory: scenes/classroom-cubby-top.yaml
  history:
  - utterance: Shift forward a bit.
    reply: "global:\n    shift:\n        forward: 0.03\nI'm moving a bit forward."
  utterance: Too far, bring it back halfway.
  expect:
    outcome: change
    position:
      at: all
      direction: back
