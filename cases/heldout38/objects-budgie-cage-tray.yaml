# cases/heldout38: held-back set, never tune on it (see README.md)
cases:
- id: obj-bgc-vel-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Could you get a move on? She wants to get back in her cage.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-bgc-vel-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: You're going a touch too quick for my liking.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.55, 0.95]}
- id: obj-bgc-vel-03
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Take it much slower round the little mirror, it wobbles.
  expect:
    outcome: change
    velocity: {at: {near: mirror}, factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 20, 21, 22, 23]}
- id: obj-bgc-vel-04
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Go fifty percent faster, would you.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.4, 1.6]}
- id: obj-bgc-frc-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Scrub a bit harder, the droppings are stuck on.
  expect:
    outcome: change
    force: {at: all, factor: [1.05, 1.6]}
- id: obj-bgc-frc-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Ease off the pressure by the seed dish, you'll tip it over.
  expect:
    outcome: change
    force: {at: {near: seed dish}, factor: down, unchanged: &id002 [6, 7, 8, 9, 10, 11, 12, 13, 19, 20, 21, 22, 23]}
- id: obj-bgc-frc-03
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Go way lighter, that tray's only thin plastic.
  expect:
    outcome: change
    force: {at: all, factor: [0.33, 0.56]}
- id: obj-bgc-pos-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Get in closer to the cuttlefish, there's bits all round it.
  expect:
    outcome: change
    position: {at: {near: cuttlefish bone}, toward: cuttlefish bone}
- id: obj-bgc-pos-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Give the water bottle a wide berth, I don't want it knocked off.
  expect:
    outcome: change
    position: {at: {near: water bottle}, away_from: water bottle}
- id: obj-bgc-pos-03
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Shuffle it leftwards a smidge, you're leaving a grubby strip.
  expect:
    outcome: change
    position: {at: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23], direction: left}
- id: obj-bgc-pos-04
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Move it forward an inch or so.
  expect:
    outcome: change
    position: {at: *id001, direction: forward}
- id: obj-bgc-pos-05
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Not so near the swing, it keeps catching on the cloth.
  expect:
    outcome: change
    position: {at: {near: swing}, away_from: swing}
- id: obj-bgc-pos-06
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Nudge it over to the right, there's a clump by the bars on that side.
  expect:
    outcome: change
    position: {at: *id001, direction: right}
- id: obj-bgc-stage-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Slow down as you come in through the door so you don't startle her.
  expect:
    outcome: change
    velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
- id: obj-bgc-stage-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Once you've finished wiping you can whip the cloth out quicker.
  expect:
    outcome: change
    velocity: {at: [25], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
- id: obj-bgc-multi-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Go slower overall, and lighter on the cuttlefish bone.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: {near: cuttlefish bone}, factor: down, unchanged: &id003 [3, 4, 5, 6, 13, 14, 15, 16, 17, 18, 19, 20, 21]}
- id: obj-bgc-multi-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Press a bit firmer all over and get in closer to the ladder.
  expect:
    outcome: change
    force: {at: all, factor: up}
    position: {at: {near: wooden ladder}, toward: wooden ladder}
- id: obj-bgc-multi-03
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Keep away from the mirror and speed up a bit while you're at it.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.6]}
    position: {at: {near: mirror}, away_from: mirror}
- id: obj-bgc-hist-01
  trajectory: scenes/budgie-cage-tray.yaml
  history:
  - utterance: Slow down near the water bottle.
    reply: "water bottle:\n    velocity: 1/2.0\nI'm slowing down near the water bottle."
  utterance: Slower still round there, she pecks at that spout.
  expect:
    outcome: change
    velocity: {at: {near: water bottle}, factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
- id: obj-bgc-hist-02
  trajectory: scenes/budgie-cage-tray.yaml
  history:
  - utterance: Push harder.
    reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
  utterance: Ooh, that's too much, she'll have the grit everywhere, go back to before.
  expect:
    outcome: change
    force: {at: all, factor: [0.4, 0.75]}
- id: obj-bgc-hist-03
  trajectory: scenes/budgie-cage-tray.yaml
  history:
  - utterance: Something's not right by the swing.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the swing?"
  utterance: You're bashing into it, keep further off.
  expect:
    outcome: change
    position: {at: {near: swing}, away_from: swing}
- id: obj-bgc-hist-04
  trajectory: scenes/budgie-cage-tray.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
  utterance: Too far now, nudge it the other way a touch.
  expect:
    outcome: change
    position: {at: *id001, direction: right}
- id: obj-bgc-asr-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: slow down buy the sea dish
  expect:
    outcome: change
    velocity: {at: {near: seed dish}, factor: down, unchanged: *id002}
- id: obj-bgc-asr-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: bit more jen tell round the cuddle fish bone
  expect:
    outcome: change
    force: {at: {near: cuttlefish bone}, factor: down, unchanged: *id003}
- id: obj-bgc-asr-03
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: could you go a little fast her with the tray please
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.6]}
- id: obj-bgc-asr-04
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: get closer to the wooden latter
  expect:
    outcome: change
    position: {at: {near: wooden ladder}, toward: wooden ladder}
- id: obj-bgc-stop-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Stop! She's flown back in.
  expect:
    outcome: stop
- id: obj-bgc-stop-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Hang on, stop, she's on the ladder.
  expect:
    outcome: stop
- id: obj-bgc-stop-03
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Stop scraping so hard on the bottom of the tray.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-bgc-clar-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Hmm, I'm not sure that's right for a birdcage.
  expect:
    outcome: clarify
- id: obj-bgc-clar-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Something looks a bit off round the ladder.
  expect:
    outcome: clarify
- id: obj-bgc-clar-03
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Ooh, I don't like how that's going.
  expect:
    outcome: clarify
- id: obj-bgc-ign-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: She's called Pickle, she'll be six in May.
  expect:
    outcome: ignore
- id: obj-bgc-ign-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: I must pick up more sandpaper sheets from the pet shop.
  expect:
    outcome: ignore
- id: obj-bgc-imp-01
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Go gentler round the nest box.
  expect:
    outcome: no_change
- id: obj-bgc-imp-02
  trajectory: scenes/budgie-cage-tray.yaml
  utterance: Can you top her water up while you're in there?
  expect:
    outcome: no_change
