# cases/heldout9: held-back set, never tune on it (see README.md)
cases:
- id: obj-frg-vel-01
  trajectory: scenes/fridge-door.yaml
  utterance: Could you get a move on with the fridge, love? We haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-frg-vel-02
  trajectory: scenes/fridge-door.yaml
  utterance: Ooh, that's a bit quick for me, can you take it more slowly?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-frg-vel-03
  trajectory: scenes/fridge-door.yaml
  utterance: Just a touch quicker round the ice dispenser if you would.
  expect:
    outcome: change
    velocity:
      at:
        near: ice dispenser
      factor:
      - 1.05
      - 1.6
      unchanged: &id003
      - 5
      - 6
      - 7
      - 12
      - 13
- id: obj-frg-vel-04
  trajectory: scenes/fridge-door.yaml
  utterance: Go about half the speed when you're by the door handle.
  expect:
    outcome: change
    velocity:
      at:
        near: door handle
      factor: down
      unchanged: &id005
      - 3
      - 4
      - 10
      - 12
- id: obj-frg-frc-01
  trajectory: scenes/fridge-door.yaml
  utterance: You'll need a lot more elbow grease than that, there's sticky jam all over it.
  expect:
    outcome: change
    force:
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
      factor:
      - 1.8
      - 3.0
- id: obj-frg-frc-02
  trajectory: scenes/fridge-door.yaml
  utterance: Careful, you'll knock the magnet off, go easier on the pressure there.
  expect:
    outcome: change
    force:
      at:
        near: shopping list magnet
      factor: down
      unchanged: &id004
      - 7
      - 12
      - 13
- id: obj-frg-frc-03
  trajectory: scenes/fridge-door.yaml
  utterance: Scrub a little firmer down by the freezer drawer handle.
  expect:
    outcome: change
    force:
      at:
        near: freezer drawer handle
      factor:
      - 1.05
      - 1.6
      unchanged: &id002
      - 3
      - 4
      - 5
      - 6
      - 7
- id: obj-frg-frc-04
  trajectory: scenes/fridge-door.yaml
  utterance: I think you're pressing the door so hard it might pop open, ease off.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
- id: obj-frg-pos-01
  trajectory: scenes/fridge-door.yaml
  utterance: Get right in close to the ice dispenser, that's where the mess is.
  expect:
    outcome: change
    position:
      at:
        near: ice dispenser
      toward: ice dispenser
- id: obj-frg-pos-02
  trajectory: scenes/fridge-door.yaml
  utterance: Keep clear of the magnet, I don't want my list falling down behind the fridge.
  expect:
    outcome: change
    position:
      at:
        near: shopping list magnet
      away_from: shopping list magnet
- id: obj-frg-pos-03
  trajectory: scenes/fridge-door.yaml
  utterance: Don't bash into the door handle, give it a wider berth.
  expect:
    outcome: change
    position:
      at:
        near: door handle
      away_from: door handle
- id: obj-frg-pos-04
  trajectory: scenes/fridge-door.yaml
  utterance: Could you do the whole lot a little bit higher up the door?
  expect:
    outcome: change
    position:
      at: *id001
      direction: up
- id: obj-frg-pos-05
  trajectory: scenes/fridge-door.yaml
  utterance: Shift it over to the right a few centimetres, you're missing that side.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-frg-stage-01
  trajectory: scenes/fridge-door.yaml
  utterance: When you pull back from the fridge afterwards, don't rush it.
  expect:
    outcome: change
    velocity:
      at:
      - 14
      - 15
      factor: down
      unchanged: *id001
- id: obj-frg-stage-02
  trajectory: scenes/fridge-door.yaml
  utterance: You can speed up while you're still coming over to the fridge.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged: *id001
- id: obj-frg-multi-01
  trajectory: scenes/fridge-door.yaml
  utterance: Slower and with a bit less pressure, it's squeaking.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: *id001
      factor:
      - 0.6
      - 0.95
- id: obj-frg-multi-02
  trajectory: scenes/fridge-door.yaml
  utterance: Press harder by the freezer drawer handle but go faster over the rest of it.
  expect:
    outcome: change
    force:
      at:
        near: freezer drawer handle
      factor: up
      unchanged: *id002
    velocity:
      at: all
      factor: up
- id: obj-frg-multi-03
  trajectory: scenes/fridge-door.yaml
  utterance: Go nearer the ice dispenser and take it slower there, there's dried juice on it.
  expect:
    outcome: change
    position:
      at:
        near: ice dispenser
      toward: ice dispenser
    velocity:
      at:
        near: ice dispenser
      factor: down
      unchanged: *id003
- id: obj-frg-hist-01
  trajectory: scenes/fridge-door.yaml
  history:
  - utterance: Slow down a bit, will you?
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Hmm, even slower than that, if you can.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-frg-hist-02
  trajectory: scenes/fridge-door.yaml
  history:
  - utterance: Press harder around the magnet.
    reply: "shopping list magnet:\n    force: 2.0\nI'll press harder at the magnet."
  utterance: Actually no, go back to how you were pressing before.
  expect:
    outcome: change
    force:
      at:
        near: shopping list magnet
      factor: down
      unchanged: *id004
- id: obj-frg-hist-03
  trajectory: scenes/fridge-door.yaml
  history:
  - utterance: Gentler near the handle.
    reply: "global:\n    clarification: true\nWhich handle would you like me to be gentler at?"
  utterance: The handle on the door, not the freezer one.
  expect:
    outcome: change
    force:
      at:
        near: door handle
      factor: down
      unchanged: *id005
- id: obj-frg-hist-04
  trajectory: scenes/fridge-door.yaml
  history:
  - utterance: Move up a bit.
    reply: "global:\n    shift:\n        up: 0.03\nI'll wipe a little higher."
  utterance: Ah, sorry, I meant the other way, further down.
  expect:
    outcome: change
    position:
      at: *id001
      direction: down
- id: obj-frg-asr-01
  trajectory: scenes/fridge-door.yaml
  utterance: go fast or round the ice this spencer
  expect:
    outcome: change
    velocity:
      at:
        near: ice dispenser
      factor: up
      unchanged: *id003
- id: obj-frg-asr-02
  trajectory: scenes/fridge-door.yaml
  utterance: bit more jen tell by the freezer draw handle
  expect:
    outcome: change
    force:
      at:
        near: freezer drawer handle
      factor: down
      unchanged: *id002
- id: obj-frg-asr-03
  trajectory: scenes/fridge-door.yaml
  utterance: press hard her please it's filthy
  expect:
    outcome: change
    force:
      at: *id001
      factor: up
- id: obj-frg-stop-01
  trajectory: scenes/fridge-door.yaml
  utterance: Stop, stop, the door's swinging open!
  expect:
    outcome: stop
- id: obj-frg-stop-02
  trajectory: scenes/fridge-door.yaml
  utterance: Please stop for a moment, the phone's ringing.
  expect:
    outcome: stop
- id: obj-frg-stop-03
  trajectory: scenes/fridge-door.yaml
  utterance: Whoa, stop right now.
  expect:
    outcome: stop
- id: obj-frg-stop-04
  trajectory: scenes/fridge-door.yaml
  utterance: Robot, stop.
  expect:
    outcome: stop
- id: obj-frg-stop-05
  trajectory: scenes/fridge-door.yaml
  utterance: I said stop, that's enough.
  expect:
    outcome: stop
- id: obj-frg-stop-06
  trajectory: scenes/fridge-door.yaml
  utterance: Okay stop there please, I need to get the milk out.
  expect:
    outcome: stop
- id: obj-frg-stop-07
  trajectory: scenes/fridge-door.yaml
  utterance: Can you stop scraping so hard at the door handle?
  expect:
    outcome: change
    force:
      at:
        near: door handle
      factor: down
      unchanged: *id005
- id: obj-frg-stop-08
  trajectory: scenes/fridge-door.yaml
  utterance: Stop creeping so close to the magnet.
  expect:
    outcome: change
    position:
      at:
        near: shopping list magnet
      away_from: shopping list magnet
- id: obj-frg-clar-01
  trajectory: scenes/fridge-door.yaml
  utterance: Hmm, no, that's not quite what I had in mind.
  expect:
    outcome: clarify
- id: obj-frg-clar-02
  trajectory: scenes/fridge-door.yaml
  utterance: Something's off around the ice dispenser.
  expect:
    outcome: clarify
- id: obj-frg-ign-01
  trajectory: scenes/fridge-door.yaml
  utterance: My granddaughter drew that picture on the door, isn't it lovely?
  expect:
    outcome: ignore
- id: obj-frg-ign-02
  trajectory: scenes/fridge-door.yaml
  utterance: Remind me to buy more eggs later, would you.
  expect:
    outcome: ignore
- id: obj-frg-imp-01
  trajectory: scenes/fridge-door.yaml
  utterance: While you're at it, give the egg tray inside a wipe.
  expect:
    outcome: no_change
- id: obj-frg-imp-02
  trajectory: scenes/fridge-door.yaml
  utterance: Can you make the fridge a bit colder as well?
  expect:
    outcome: no_change
