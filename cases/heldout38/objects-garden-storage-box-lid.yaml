# cases/heldout38: held-back set, never tune on it (see README.md)
cases:
- id: obj-gsb-vel-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Can you pick up the pace a little?
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.6]}
- id: obj-gsb-vel-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Slow it right down, there's no rush on this.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.33, 0.6]}
- id: obj-gsb-vel-03
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Faster past the seed tray, there's nothing in it yet.
  expect:
    outcome: change
    velocity: {at: {near: seed tray}, factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 19, 20, 21, 22, 27, 28, 29]}
- id: obj-gsb-vel-04
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Halve your speed on this lid, will you.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.45, 0.55]}
- id: obj-gsb-frc-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Put some elbow grease into it, that's bird muck on there.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-gsb-frc-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Lighter round the gloves, they're my good ones.
  expect:
    outcome: change
    force: {at: {near: gardening gloves}, factor: down, unchanged: &id002 [3, 4, 5, 10, 11, 12, 13, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29]}
- id: obj-gsb-frc-03
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: About a third less pressure, please.
  expect:
    outcome: change
    force: {at: all, factor: [0.6, 0.72]}
- id: obj-gsb-pos-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Wipe a bit closer to the pots, there's soil spilt there.
  expect:
    outcome: change
    position: {at: {near: plant pots}, toward: plant pots}
- id: obj-gsb-pos-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Don't go right up against the watering can, it'll drip everywhere.
  expect:
    outcome: change
    position: {at: {near: watering can}, away_from: watering can}
- id: obj-gsb-pos-03
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Shift everything a few centimetres to the right.
  expect:
    outcome: change
    position: {at: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: right}
- id: obj-gsb-pos-04
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: You're hanging over the far edge, pull it back a couple of centimetres.
  expect:
    outcome: change
    position: {at: *id001, direction: back}
- id: obj-gsb-pos-05
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Steer clear of the secateurs, they're sharp.
  expect:
    outcome: change
    position: {at: {near: secateurs}, away_from: secateurs}
- id: obj-gsb-pos-06
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Go nearer the trowel, it's left a muddy patch.
  expect:
    outcome: change
    position: {at: {near: trowel}, toward: trowel}
- id: obj-gsb-stage-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Be quicker getting over to the box to start with.
  expect:
    outcome: change
    velocity: {at: [1, 2], factor: up, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29]}
- id: obj-gsb-stage-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Take it steady lifting off at the end, don't flick mud about.
  expect:
    outcome: change
    velocity: {at: [30, 31], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28]}
- id: obj-gsb-multi-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Slower, and a bit softer all over.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: [0.55, 0.95]}
- id: obj-gsb-multi-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Gentler by the secateurs, and quicker everywhere else.
  expect:
    outcome: change
    velocity: {at: [7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], factor: up}
    force: {at: {near: secateurs}, factor: down, unchanged: &id003 [3, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29]}
- id: obj-gsb-multi-03
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Move over to the left a little and go easier on the pressure.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position: {at: *id001, direction: left}
- id: obj-gsb-hist-01
  trajectory: scenes/garden-storage-box-lid.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Mm, a tad more.
  expect:
    outcome: change
    velocity: {at: *id001, factor: [1.05, 1.8]}
- id: obj-gsb-hist-02
  trajectory: scenes/garden-storage-box-lid.yaml
  history:
  - utterance: Be gentler near the trowel.
    reply: "trowel:\n    force: 1/2.0\nI'm being gentler near the trowel."
  utterance: Sorry, I meant the seed tray, not the trowel.
  expect:
    outcome: change
    force: {at: {near: seed tray}, factor: down, unchanged: [3, 4, 5, 6, 7, 19, 20, 21, 22, 27, 28, 29]}
- id: obj-gsb-hist-03
  trajectory: scenes/garden-storage-box-lid.yaml
  history:
  - utterance: Keep away from the watering can.
    reply: "watering can:\n    attract: 1/2.0\nI'm keeping away from the watering can."
  utterance: Bit further off still.
  expect:
    outcome: change
    position: {at: [22], away_from: watering can}
- id: obj-gsb-hist-04
  trajectory: scenes/garden-storage-box-lid.yaml
  history:
  - utterance: That's not great around the gloves.
    reply: "global:\n    clarification: true\nWhat would you like me to change around the gloves?"
  utterance: Slow down there, they keep sliding about.
  expect:
    outcome: change
    velocity: {at: {near: gardening gloves}, factor: down, unchanged: *id002}
- id: obj-gsb-asr-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: be gentler round the seek a tours
  expect:
    outcome: change
    force: {at: {near: secateurs}, factor: down, unchanged: *id003}
- id: obj-gsb-asr-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: closer to the what a ring can please
  expect:
    outcome: change
    position: {at: {near: watering can}, toward: watering can}
- id: obj-gsb-asr-03
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: slow dan near the plant parts
  expect:
    outcome: change
    velocity: {at: {near: plant pots}, factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]}
- id: obj-gsb-asr-04
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: pressed a bit harder please
  expect:
    outcome: change
    force: {at: all, factor: [1.05, 1.6]}
- id: obj-gsb-stop-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Right, stop now please, that's the lot.
  expect:
    outcome: stop
- id: obj-gsb-stop-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Whoa, stop! The cat's jumped up.
  expect:
    outcome: stop
- id: obj-gsb-stop-03
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Stop going near the seed tray, it's got seedlings in.
  expect:
    outcome: change
    position: {at: {near: seed tray}, away_from: seed tray}
- id: obj-gsb-clar-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Hmm, that's not really doing it.
  expect:
    outcome: clarify
- id: obj-gsb-clar-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: I'm not happy with what you're doing by the trowel.
  expect:
    outcome: clarify
- id: obj-gsb-clar-03
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Er, no, that's wrong, that is.
  expect:
    outcome: clarify
- id: obj-gsb-ign-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: The tomatoes have gone mad this year.
  expect:
    outcome: ignore
- id: obj-gsb-ign-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Did you hear that blackbird just now?
  expect:
    outcome: no_change
- id: obj-gsb-imp-01
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Mind the hosepipe when you go past it.
  expect:
    outcome: no_change
- id: obj-gsb-imp-02
  trajectory: scenes/garden-storage-box-lid.yaml
  utterance: Can you give the bird feeder a wipe too?
  expect:
    outcome: no_change
