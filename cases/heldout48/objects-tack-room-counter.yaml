# cases/heldout48: held-back set, never tune on it (see README.md)
cases:
- id: obj-tck-vel-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: Can you speed up a bit? I want the horses out before it rains.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-tck-vel-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Half the speed, please, you're slopping water about.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-tck-vel-03
  trajectory: scenes/tack-room-counter.yaml
  utterance: Slow down where the saddle soap is, I don't want it knocked off.
  expect:
    outcome: change
    velocity:
      at: {near: saddle soap}
      factor: down
      unchanged: [10, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tck-vel-04
  trajectory: scenes/tack-room-counter.yaml
  utterance: You can go double speed past the grooming box, it's all clear there.
  expect:
    outcome: change
    velocity:
      at: {near: grooming box}
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-tck-frc-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: Put some elbow grease into it, this muck's caked on.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-tck-frc-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Go easy on the pressure near the head collar, the leather's brand new.
  expect:
    outcome: change
    force:
      at: {near: head collar}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-tck-frc-03
  trajectory: scenes/tack-room-counter.yaml
  utterance: Could you press about fifty percent harder?
  expect:
    outcome: change
    force:
      at: all
      factor: [1.4, 1.6]
- id: obj-tck-pos-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: Get right in next to the hoof picks, there's grit all round them.
  expect:
    outcome: change
    position:
      at: {near: hoof picks}
      toward: hoof picks
- id: obj-tck-pos-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Keep well clear of the fly spray, the nozzle's all sticky.
  expect:
    outcome: change
    position:
      at: {near: fly spray}
      away_from: fly spray
- id: obj-tck-pos-03
  trajectory: scenes/tack-room-counter.yaml
  utterance: Come a bit closer to the comb, you're leaving a ring round it.
  expect:
    outcome: change
    position:
      at: {near: curry comb}
      toward: curry comb
- id: obj-tck-pos-04
  trajectory: scenes/tack-room-counter.yaml
  utterance: Move over to the right a touch.
  expect:
    outcome: change
    position:
      at: &id001 [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      direction: right
- id: obj-tck-pos-05
  trajectory: scenes/tack-room-counter.yaml
  utterance: Bring it back towards me a little, you're reaching too far.
  expect:
    outcome: change
    position:
      at: *id001
      direction: back
- id: obj-tck-pos-06
  trajectory: scenes/tack-room-counter.yaml
  utterance: Drop the whole thing down a couple of centimetres.
  expect:
    outcome: change
    position:
      at: *id001
      direction: down
- id: obj-tck-stage-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: Don't hang about on the way over to the counter.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: &id002 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
- id: obj-tck-stage-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Ease off the speed as you lift away at the end.
  expect:
    outcome: change
    velocity:
      at: [21, 22]
      factor: down
      unchanged: *id002
- id: obj-tck-multi-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: Quicker, and a bit lighter too.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-tck-multi-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Scrub harder round the curry comb but stay clear of the head collar.
  expect:
    outcome: change
    force:
      at: {near: curry comb}
      factor: up
      unchanged: [3, 4, 5, 6, 7, 16, 17, 18, 19, 20]
    position:
      at: {near: head collar}
      away_from: head collar
- id: obj-tck-multi-03
  trajectory: scenes/tack-room-counter.yaml
  utterance: Slower near the hoof picks, and shift the lot a little to the right.
  expect:
    outcome: change
    velocity:
      at: {near: hoof picks}
      factor: down
      unchanged: [3, 4, 13, 14, 15, 16, 17, 18, 19, 20]
    position:
      at: *id001
      direction: right
- id: obj-tck-hist-01
  trajectory: scenes/tack-room-counter.yaml
  history:
  - {utterance: Press a bit harder., reply: "global:\n    force: 1.5\nI'm pressing a little harder."}
  utterance: Ease it back a touch from that.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-tck-hist-02
  trajectory: scenes/tack-room-counter.yaml
  history:
  - {utterance: Slow down near the hoof picks., reply: "hoof picks:\n    velocity: 1/2.0\nI'm slowing down near the hoof picks."}
  utterance: Sorry, no, I meant by the saddle soap.
  expect:
    outcome: change
    velocity:
      at: {near: saddle soap}
      factor: down
- id: obj-tck-hist-03
  trajectory: scenes/tack-room-counter.yaml
  history:
  - {utterance: Go quite a lot faster., reply: "global:\n    velocity: 2.5\nI'm going a lot faster."}
  utterance: Ooh, that's too quick now, drop it back a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.38, 0.95]
- id: obj-tck-hist-04
  trajectory: scenes/tack-room-counter.yaml
  history:
  - {utterance: I don't like what it's doing by the fly spray., reply: "global:\n    clarification: true\nWhat would you like me to change by the fly spray?"}
  utterance: Just don't get so close to it.
  expect:
    outcome: change
    position:
      at: {near: fly spray}
      away_from: fly spray
- id: obj-tck-asr-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: go gentle or near the saddle soap
  expect:
    outcome: change
    force:
      at: {near: saddle soap}
      factor: down
      unchanged: [10, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tck-asr-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: mover to the right a bit
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-tck-asr-03
  trajectory: scenes/tack-room-counter.yaml
  utterance: get closer to the hoof pics
  expect:
    outcome: change
    position:
      at: {near: hoof picks}
      toward: hoof picks
- id: obj-tck-asr-04
  trajectory: scenes/tack-room-counter.yaml
  utterance: slow down by the grooming socks
  expect:
    outcome: change
    velocity:
      at: {near: grooming box}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-tck-stop-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: Whoa, whoa, stop, the cat's up on the counter.
  expect: {outcome: stop}
- id: obj-tck-stop-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Okay, stop it now.
  expect: {outcome: stop}
- id: obj-tck-stop-03
  trajectory: scenes/tack-room-counter.yaml
  utterance: Stop scrubbing so hard around the hoof picks, you'll scratch the varnish.
  expect:
    outcome: change
    force:
      at: {near: hoof picks}
      factor: down
      unchanged: [3, 4, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tck-clar-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: That's not quite what I had in mind.
  expect: {outcome: clarify}
- id: obj-tck-clar-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Hmm. Not like that by the head collar.
  expect: {outcome: clarify}
- id: obj-tck-clar-03
  trajectory: scenes/tack-room-counter.yaml
  utterance: Oh, I don't know, it just looks wrong somehow.
  expect: {outcome: clarify}
- id: obj-tck-ign-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: Bramble's been off her feed all week, poor thing.
  expect: {outcome: ignore}
- id: obj-tck-ign-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Have you seen the farrier's number anywhere, love?
  expect: {outcome: no_change}
- id: obj-tck-imp-01
  trajectory: scenes/tack-room-counter.yaml
  utterance: Go slower near the water bucket.
  expect: {outcome: no_change}
- id: obj-tck-imp-02
  trajectory: scenes/tack-room-counter.yaml
  utterance: Wipe round the saddle rack as well while you're at it.
  expect: {outcome: no_change}
