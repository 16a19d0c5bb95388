# cases/heldout36: held-back set, never tune on it (see README.md)
cases:
- id: obj-pnt-vel-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Could you speed up a bit? I want to get painting before lunch.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-pnt-vel-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Slow right down round the water pot, I don't want it knocked over.
  expect:
    outcome: change
    velocity:
      at:
        near: water pot
      factor: down
      unchanged:
        near: tissue box
- id: obj-pnt-vel-03
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: That's far too quick for my liking.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-pnt-vel-04
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Honestly, it's crawling along, you can double the speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: obj-pnt-frc-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Press a bit harder, there's dried paint stuck on there.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-pnt-frc-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Ease off the pressure near the palette, it's only a thin sheet.
  expect:
    outcome: change
    force:
      at:
        near: wet palette
      factor: down
      unchanged:
        near: water pot
- id: obj-pnt-frc-03
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Use about half the force you're using now.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: obj-pnt-pos-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Get in closer to the brush holder, there's a ring of gunk round it.
  expect:
    outcome: change
    position:
      at:
        near: brush holder
      toward: brush holder
- id: obj-pnt-pos-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Keep well clear of the lamp, the arm on it is a bit wobbly.
  expect:
    outcome: change
    position:
      at:
        near: magnifier lamp
      away_from: magnifier lamp
- id: obj-pnt-pos-03
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Don't get so close to the tissues.
  expect:
    outcome: change
    position:
      at:
        near: tissue box
      away_from: tissue box
- id: obj-pnt-pos-04
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Could you shift the cloth over leftwards a touch?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-pnt-pos-05
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Come back towards me a little, you're reaching too far.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-pnt-pos-06
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Move a little higher, you keep catching the lips of the pots.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-pnt-stage-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Take it slower when you're coming in to start.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      - 3
      factor: down
      unchanged: &id001
      - 5
      - 7
      - 9
      - 12
      - 14
      - 16
- id: obj-pnt-stage-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: On your way out afterwards you can get a move on.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged: *id001
- id: obj-pnt-multi-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Slower and a bit lighter, please.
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
- id: obj-pnt-multi-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Speed up, but be gentler around the wet palette.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: wet palette
      factor: down
      unchanged:
        near: water pot
- id: obj-pnt-multi-03
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Come closer to the paint rack and push harder there, it's all sticky.
  expect:
    outcome: change
    position:
      at:
        near: paint rack
      toward: paint rack
    force:
      at:
        near: paint rack
      factor: up
      unchanged:
        near: wet palette
- id: obj-pnt-hist-01
  trajectory: scenes/hobby-paint-desk.yaml
  history:
  - utterance: Slow down a bit near the water pot.
    reply: "water pot:\n    velocity: 1/1.5\nI'm slowing down a little near the water pot."
  utterance: Ooh, a smidge more than that round the pot.
  expect:
    outcome: change
    velocity:
      at:
        near: water pot
      factor: down
      unchanged:
        near: tissue box
- id: obj-pnt-hist-02
  trajectory: scenes/hobby-paint-desk.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
  utterance: No, that's too much, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: obj-pnt-hist-03
  trajectory: scenes/hobby-paint-desk.yaml
  history:
  - utterance: Be a bit more careful round the lamp.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the magnifier lamp?"
  utterance: Just slow down when you're near it.
  expect:
    outcome: change
    velocity:
      at:
        near: magnifier lamp
      factor: down
      unchanged:
        near: wet palette
- id: obj-pnt-hist-04
  trajectory: scenes/hobby-paint-desk.yaml
  history:
  - utterance: Move closer to the tissue box.
    reply: "tissue box:\n    attract: 2.0\nI'm moving closer to the tissue box."
  utterance: Sorry, I meant the paint rack, not the tissues.
  expect:
    outcome: change
    position:
      at:
        near: paint rack
      toward: paint rack
- id: obj-pnt-asr-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: go slow or by the brush hold her
  expect:
    outcome: change
    velocity:
      at:
        near: brush holder
      factor: down
      unchanged:
        near: wet palette
- id: obj-pnt-asr-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: press hard or on the wet pallet
  expect:
    outcome: change
    force:
      at:
        near: wet palette
      factor: up
      unchanged:
        near: magnifier lamp
- id: obj-pnt-asr-03
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: get closer to the water pop
  expect:
    outcome: change
    position:
      at:
        near: water pot
      toward: water pot
- id: obj-pnt-asr-04
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: can you go a bit quick or please
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-pnt-stop-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Stop! Stop, you've nearly knocked the water over!
  expect: &id002
    outcome: stop
- id: obj-pnt-stop-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Please stop now, my daughter's at the door.
  expect: *id002
- id: obj-pnt-stop-03
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Stop rubbing so hard on the paint rack.
  expect:
    outcome: change
    force:
      at:
        near: paint rack
      factor: down
      unchanged:
        near: wet palette
- id: obj-pnt-clar-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Hmm, no, that's not really what I was picturing.
  expect: &id003
    outcome: clarify
- id: obj-pnt-clar-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Something's a bit off around the brushes.
  expect: *id003
- id: obj-pnt-clar-03
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Oh dear, I'm not so sure about that.
  expect: *id003
- id: obj-pnt-ign-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: I've finally finished the last of my little soldiers.
  expect:
    outcome: ignore
- id: obj-pnt-ign-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Is that the kettle whistling downstairs?
  expect: &id004
    outcome: no_change
- id: obj-pnt-imp-01
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Be careful around the glue gun.
  expect: *id004
- id: obj-pnt-imp-02
  trajectory: scenes/hobby-paint-desk.yaml
  utterance: Give the cutting mat an extra rub while you're there.
  expect: *id004
