# cases/heldout57: held-back set, never tune on it (see README.md)
cases:
- id: obj-crv-vel-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Could you get a shift on? We want to eat before it gets dark.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-crv-vel-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Oh, that's far too quick, love, take it a lot slower.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.33, 0.56]}
- id: obj-crv-vel-03
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Go slowly past my reading glasses, they're my only pair.
  expect:
    outcome: change
    velocity:
      at: {near: reading glasses}
      factor: down
      unchanged: [10, 11, 20, 21, 24, 25]
- id: obj-crv-vel-04
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Speed it up by about a third.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.2, 1.5]}
- id: obj-crv-frc-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: You're rubbing that table like it owes you money, ease off a bit.
  expect:
    outcome: change
    force: {at: all, factor: [0.5, 0.95]}
- id: obj-crv-frc-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: There's jam stuck down by the biscuit tin, put some more elbow grease into it there.
  expect:
    outcome: change
    force:
      at: {near: biscuit tin}
      factor: up
      unchanged: [4, 5, 8, 9, 14, 15]
- id: obj-crv-frc-03
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: A touch more pressure all over, it's still smeary.
  expect:
    outcome: change
    force: {at: all, factor: [1.05, 1.6]}
- id: obj-crv-pos-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Get right in next to the fruit bowl, the crumbs all collect there.
  expect:
    outcome: change
    position:
      at: {near: fruit bowl}
      toward: fruit bowl
- id: obj-crv-pos-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Don't go so near the tissue box, you'll get it all soggy.
  expect:
    outcome: change
    position:
      at: {near: tissue box}
      away_from: tissue box
- id: obj-crv-pos-03
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Give the salt and pepper a wider berth, would you.
  expect:
    outcome: change
    position:
      at: {near: salt and pepper pots}
      away_from: salt and pepper pots
- id: obj-crv-pos-04
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Can you wipe a bit more over to the left? You keep missing that side.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-crv-pos-05
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Stretch out a bit further forward, you're leaving the far end of the table.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-crv-pos-06
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Can you get up close to the atlas? There's a tea ring right by it.
  expect:
    outcome: change
    position:
      at: {near: road atlas}
      toward: road atlas
- id: obj-crv-stage-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: On your way back out you can get a move on.
  expect:
    outcome: change
    velocity: {at: [28, 29], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20,
        21, 22, 23, 24, 25]}
- id: obj-crv-stage-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Take it nice and steady as you come down onto the table.
  expect:
    outcome: change
    velocity: {at: [2], factor: down, unchanged: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22,
        23, 24, 25]}
- id: obj-crv-multi-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Slower, and not so heavy-handed.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-crv-multi-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Speed up generally, but be gentle round my glasses.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: reading glasses}
      factor: down
      unchanged: [10, 11, 20, 21, 24, 25]
- id: obj-crv-multi-03
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Keep clear of the atlas and press a little harder everywhere else.
  expect:
    outcome: change
    position:
      at: {near: road atlas}
      away_from: road atlas
    force: {at: [4, 5, 17, 18, 20, 21], factor: [1.05, 1.6]}
- id: obj-crv-hist-01
  trajectory: scenes/caravan-dinette-table.yaml
  history:
  - utterance: Slow down a bit near the tissues.
    reply: "tissue box:\n    velocity: 1/1.5\nI'll slow down a little by the tissue box."
  utterance: A wee bit more of the same, pet.
  expect:
    outcome: change
    velocity:
      at: {near: tissue box}
      factor: down
      unchanged: [4, 5, 8, 9, 24, 25]
- id: obj-crv-hist-02
  trajectory: scenes/caravan-dinette-table.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: No, that's worse, go back to how you had it before.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-crv-hist-03
  trajectory: scenes/caravan-dinette-table.yaml
  history:
  - utterance: Move over to the right a bit.
    reply: "global:\n    shift:\n        right: 0.03\nI'm moving a little to the right."
  utterance: Not that way, the opposite way, dear.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-crv-hist-04
  trajectory: scenes/caravan-dinette-table.yaml
  history:
  - utterance: Hmm, I don't like what it's doing by the fruit bowl.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the fruit bowl?"
  utterance: You're dawdling round it, speed up there.
  expect:
    outcome: change
    velocity:
      at: {near: fruit bowl}
      factor: up
      unchanged: [4, 5, 8, 9, 24, 25]
- id: obj-crv-asr-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: slow down by the biscuit ten
  expect:
    outcome: change
    velocity:
      at: {near: biscuit tin}
      factor: down
      unchanged: [4, 5, 8, 9, 14, 15]
- id: obj-crv-asr-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: keep a way from the rode atlas please
  expect:
    outcome: change
    position:
      at: {near: road atlas}
      away_from: road atlas
- id: obj-crv-asr-03
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: press hard or around the sort and pepper pots
  expect:
    outcome: change
    force:
      at: {near: salt and pepper pots}
      factor: up
      unchanged: [4, 5, 8, 9, 24, 25]
- id: obj-crv-asr-04
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: can you go a bit fast are
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.7]}
- id: obj-crv-stop-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Stop! The tin's going to go over!
  expect: {outcome: stop}
- id: obj-crv-stop-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Right, that's plenty, you can stop now, thanks.
  expect: {outcome: stop}
- id: obj-crv-stop-03
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Stop scrubbing so hard, it's only a table.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-crv-clar-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Hmm, that's not how I'd have done it.
  expect: {outcome: clarify}
- id: obj-crv-clar-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Something's not right over by the biscuit tin.
  expect: {outcome: clarify}
- id: obj-crv-clar-03
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Oh dear, no, no, not like that.
  expect: {outcome: clarify}
- id: obj-crv-ign-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: We're heading up to the Lakes tomorrow if the weather holds.
  expect: {outcome: ignore}
- id: obj-crv-ign-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Ken, have you seen my phone charger anywhere?
  expect: {outcome: no_change}
- id: obj-crv-imp-01
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Mind the kettle when you get to it.
  expect: {outcome: no_change}
- id: obj-crv-imp-02
  trajectory: scenes/caravan-dinette-table.yaml
  utterance: Go slower round the teapot.
  expect: {outcome: no_change}
