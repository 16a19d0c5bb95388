# cases/heldout42: held-back set, never tune on it (see README.md)
cases:
- id: obj-gtc-vel-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Crikey, you're slow. Get a move on, will you.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-gtc-vel-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Ease up on the speed a fair bit, you're flinging grime about.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-gtc-vel-03
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Speed up by about a third, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.42]
- id: obj-gtc-vel-04
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Go really slowly past the radio, the aerial's loose.
  expect:
    outcome: change
    velocity:
      at: {near: radio}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 15, 16, 17]
- id: obj-gtc-frc-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: That grease is baked on, you'll have to bear down an awful lot harder.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: obj-gtc-frc-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Lighter on the pressure round the tyre pressure gauge, the dial glass is cracked.
  expect:
    outcome: change
    force:
      at: {near: tyre pressure gauge}
      factor: down
      unchanged: &id003 [3, 4, 9, 10, 11, 12, 13, 14, 15]
- id: obj-gtc-frc-03
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Scrub harder round the oil can, there's a ring of gunk under it.
  expect:
    outcome: change
    force:
      at: {near: oil can}
      factor: up
      unchanged: &id002 [3, 4, 5, 6, 7, 11, 12, 13, 14, 15, 16, 17]
- id: obj-gtc-pos-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Tuck in nearer the socket set, there's swarf all round it.
  expect:
    outcome: change
    position:
      at: {near: socket set}
      toward: socket set
- id: obj-gtc-pos-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Give the torque wrench a wider berth.
  expect:
    outcome: change
    position:
      at: {near: torque wrench}
      away_from: torque wrench
- id: obj-gtc-pos-03
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Nudge it up a little, you're catching the rubber mat.
  expect:
    outcome: change
    position:
      at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: up
- id: obj-gtc-pos-04
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Bit further to the left, you're missing the edge on that side.
  expect:
    outcome: change
    position:
      at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: left
- id: obj-gtc-pos-05
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Pull it back towards you a bit, you're going over the far lip.
  expect:
    outcome: change
    position:
      at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: back
- id: obj-gtc-pos-06
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Not so close to the radio, you'll knock the tuning dial.
  expect:
    outcome: change
    position:
      at: {near: radio}
      away_from: radio
- id: obj-gtc-stage-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Nice and slow when you first come in, please.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
- id: obj-gtc-stage-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Once you're done and lifting off, you can hurry it up.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
- id: obj-gtc-multi-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Faster and harder, it's only an old chest, you won't hurt it.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: obj-gtc-multi-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Slow down by the jar of screws and press a bit lighter there too.
  expect:
    outcome: change
    velocity:
      at: {near: jar of screws}
      factor: down
      unchanged: &id001 [3, 4, 6, 7, 8, 9, 10, 12, 13, 14]
    force:
      at: {near: jar of screws}
      factor: down
      unchanged: *id001
- id: obj-gtc-multi-03
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Get closer to the oil can but don't press as hard there.
  expect:
    outcome: change
    position:
      at: {near: oil can}
      toward: oil can
    force:
      at: {near: oil can}
      factor: down
      unchanged: *id002
- id: obj-gtc-hist-01
  trajectory: scenes/garage-tool-chest.yaml
  history:
  - {utterance: Slow down., reply: "global:\n    velocity: 1/2.0\nI'm slowing down."}
  utterance: Hmm, that's too slow now, split the difference.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.8]
- id: obj-gtc-hist-02
  trajectory: scenes/garage-tool-chest.yaml
  history:
  - {utterance: Stay away from the radio., reply: "radio:\n    attract: 1/2.0\nI'm keeping away from the radio."}
  utterance: Even further away from it than that.
  expect:
    outcome: change
    position:
      at: {closest: radio, count: 1}
      away_from: radio
- id: obj-gtc-hist-03
  trajectory: scenes/garage-tool-chest.yaml
  history:
  - {utterance: Be gentler on the socket set., reply: "socket set:\n    force: 1/2.0\nI'll be gentler around the\
      \ socket set."}
  utterance: No, sorry, I meant the jar of screws.
  expect:
    outcome: change
    force:
      at: {near: jar of screws}
      factor: down
      unchanged: [7, 8, 9]
- id: obj-gtc-hist-04
  trajectory: scenes/garage-tool-chest.yaml
  history:
  - {utterance: That's not doing it for me., reply: "global:\n    clarification: true\nWhat would you like me to\
      \ change?"}
  utterance: Just quicker, really.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-gtc-asr-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: slow down near the tyre precious gauge
  expect:
    outcome: change
    velocity:
      at: {near: tyre pressure gauge}
      factor: down
      unchanged: *id003
- id: obj-gtc-asr-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: can you go fast sir
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-gtc-asr-03
  trajectory: scenes/garage-tool-chest.yaml
  utterance: go closer to the sock it set
  expect:
    outcome: change
    position:
      at: {near: socket set}
      toward: socket set
- id: obj-gtc-asr-04
  trajectory: scenes/garage-tool-chest.yaml
  utterance: less falls by the jaw of screws
  expect:
    outcome: change
    force:
      at: {near: jar of screws}
      factor: down
      unchanged: *id001
- id: obj-gtc-stop-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Whoa, stop, you've snagged the extension lead!
  expect: {outcome: stop}
- id: obj-gtc-stop-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Okay, stop please, I need to get in the top drawer.
  expect: {outcome: stop}
- id: obj-gtc-stop-03
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Stop dawdling round the jar of screws.
  expect:
    outcome: change
    velocity:
      at: {near: jar of screws}
      factor: up
      unchanged: *id001
- id: obj-gtc-clar-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Hmm. That's not what I had in mind.
  expect: {outcome: clarify}
- id: obj-gtc-clar-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Something about the way you're going round the radio bothers me.
  expect: {outcome: clarify}
- id: obj-gtc-clar-03
  trajectory: scenes/garage-tool-chest.yaml
  utterance: That isn't really working, is it?
  expect: {outcome: clarify}
- id: obj-gtc-ign-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Bitter in here this morning, isn't it?
  expect: {outcome: ignore}
- id: obj-gtc-ign-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Remind me to pick up some brake fluid later.
  expect: {outcome: no_change}
- id: obj-gtc-imp-01
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Wipe the muck off the car battery while you're at it.
  expect: {outcome: no_change}
- id: obj-gtc-imp-02
  trajectory: scenes/garage-tool-chest.yaml
  utterance: Slow down when you get near the bench vice.
  expect: {outcome: no_change}
