# cases/heldout55: held-back set, never tune on it (see README.md)
cases:

- id: obj-cin-vel-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Pick up the pace, the next lot are being let in in ten minutes.
  expect:
    outcome: change
    velocity: {at: all, factor: up}

- id: obj-cin-vel-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Whoa, way too quick, slow right down.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.33, 0.56]}

- id: obj-cin-vel-03
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Could you go about twenty per cent quicker?
  expect:
    outcome: change
    velocity: {at: all, factor: [1.15, 1.25]}

- id: obj-cin-vel-04
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Slow down when you get to the USB port, there's gunk in it.
  expect:
    outcome: change
    velocity: {at: {near: USB port}, factor: down, unchanged: {near: cup holder}}

- id: obj-cin-frc-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: That armrest's filthy, you'll need to press a lot harder than that.
  expect:
    outcome: change
    force: {at: all, factor: [1.8, 3.0]}

- id: obj-cin-frc-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Lighter touch around the recline buttons, they're a bit delicate.
  expect:
    outcome: change
    force: {at: {near: recline buttons}, factor: down, unchanged: {near: cup holder}}

- id: obj-cin-frc-03
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Could you push down slightly harder in the cup holders?
  expect:
    outcome: change
    force: {at: {near: cup holder}, factor: up, unchanged: {near: seat number plate}}

- id: obj-cin-pos-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Don't go knocking the popcorn bucket over, give it a wide berth.
  expect:
    outcome: change
    position: {at: {near: popcorn bucket}, away_from: popcorn bucket}

- id: obj-cin-pos-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Get closer in to the seat number plate, it's all smeared.
  expect:
    outcome: change
    position: {at: {near: seat number plate}, toward: seat number plate}

- id: obj-cin-pos-03
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Shift forward a touch, you're missing the front end.
  expect:
    outcome: change
    position: {at: all, direction: forward}

- id: obj-cin-pos-04
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Move over to the right a bit, you keep missing that edge.
  expect:
    outcome: change
    position: {at: all, direction: right}

- id: obj-cin-pos-05
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Keep a bit further away from the USB port, I don't want it getting wet.
  expect:
    outcome: change
    position: {at: {near: USB port}, away_from: USB port}

- id: obj-cin-pos-06
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Get in tighter by the snack tray, there's salt everywhere.
  expect:
    outcome: change
    position: {at: {near: snack tray}, toward: snack tray}

- id: obj-cin-stage-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Don't rush on the way in, there are still people's coats about.
  expect:
    outcome: change
    velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}

- id: obj-cin-stage-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: When you're done and heading off, you can speed up.
  expect:
    outcome: change
    velocity: {at: [24, 25], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}

- id: obj-cin-multi-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Quicker, and not so hard, it's only a bit of spilt drink.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}

- id: obj-cin-multi-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Take it slow past the popcorn bucket, and press harder in the cup holder.
  expect:
    outcome: change
    velocity: {at: {near: popcorn bucket}, factor: down, unchanged: {near: seat number plate}}
    force: {at: {near: cup holder}, factor: up, unchanged: {near: seat number plate}}

- id: obj-cin-multi-03
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Gentler, and shift a little to the left.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position: {at: all, direction: left}

- id: obj-cin-hist-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  history:
  - utterance: Press a bit harder.
    reply: "global:\n    force: 1.5\nI'm pressing a bit harder."
  utterance: Harder still, that's still not shifting it.
  expect:
    outcome: change
    force: {at: all, factor: up}

- id: obj-cin-hist-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  history:
  - utterance: Slower near the recline buttons.
    reply: "recline buttons:\n    velocity: 1/2.0\nI'll slow down near the recline buttons."
  utterance: Sorry, no, I meant near the USB port.
  expect:
    outcome: change
    velocity: {at: {closest: USB port, count: 2}, factor: down, unchanged: {near: cup holder}}

- id: obj-cin-hist-03
  trajectory: scenes/cinema-recliner-armrest.yaml
  history:
  - utterance: Go a bit closer to the cup holder.
    reply: "cup holder:\n    attract: 1.5\nI'll go a bit closer to the cup holder."
  utterance: Undo that, it was better before you changed it.
  expect:
    outcome: change
    position: {at: {near: cup holder}, away_from: cup holder}

- id: obj-cin-hist-04
  trajectory: scenes/cinema-recliner-armrest.yaml
  history:
  - utterance: Ugh, that's not how I'd do it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Just don't go charging about so fast.
  expect:
    outcome: change
    velocity: {at: all, factor: down}

- id: obj-cin-asr-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: quick her please we still got screen four to do
  expect:
    outcome: change
    velocity: {at: all, factor: up}

- id: obj-cin-asr-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: slow down by the pop corn buck it
  expect:
    outcome: change
    velocity: {at: {near: popcorn bucket}, factor: down, unchanged: {near: seat number plate}}

- id: obj-cin-asr-03
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: press harder on the seat numb a plate
  expect:
    outcome: change
    force: {at: {near: seat number plate}, factor: up, unchanged: {near: cup holder}}

- id: obj-cin-asr-04
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: less pleasure on the snack tray
  expect:
    outcome: change
    force: {at: {near: snack tray}, factor: down, unchanged: {near: seat number plate}}

- id: obj-cin-stop-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Stop! There's a phone down the side of the seat.
  expect:
    outcome: stop

- id: obj-cin-stop-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: OK, stop please, the usher needs to get past.
  expect:
    outcome: stop

- id: obj-cin-stop-03
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Stop dragging your feet, we've got five more rows to do.
  expect:
    outcome: change
    velocity: {at: all, factor: up}

- id: obj-cin-clar-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Mm, that's not quite what I had in mind.
  expect:
    outcome: clarify

- id: obj-cin-clar-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: That bit by the snack tray looks a bit odd.
  expect:
    outcome: clarify

- id: obj-cin-clar-03
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: I don't much like the way that's going, pet.
  expect:
    outcome: clarify

- id: obj-cin-ign-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Honestly, the state people leave these seats in.
  expect:
    outcome: ignore

- id: obj-cin-ign-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Did you see the film last night? The ending was rubbish.
  expect:
    outcome: ignore

- id: obj-cin-imp-01
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Can you wipe the footrest as well?
  expect:
    outcome: no_change

- id: obj-cin-imp-02
  trajectory: scenes/cinema-recliner-armrest.yaml
  utterance: Mind the coat someone's left over the arm.
  expect:
    outcome: no_change
