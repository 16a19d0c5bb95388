# cases/heldout50: held-back set, never tune on it (see README.md)
cases:
- id: obj-flo-vel-01
  trajectory: scenes/florist-counter.yaml
  utterance: Could you do it at half the speed, love?
  expect:
    outcome: change
    velocity: {at: all, factor: [0.45, 0.55]}
- id: obj-flo-vel-02
  trajectory: scenes/florist-counter.yaml
  utterance: Crikey, you're slow. Get a move on.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-flo-vel-03
  trajectory: scenes/florist-counter.yaml
  utterance: Take it a little slower as you go past the secateurs.
  expect:
    outcome: change
    velocity: {at: {near: secateurs}, factor: down, unchanged: {near: ribbon spool}}
- id: obj-flo-vel-04
  trajectory: scenes/florist-counter.yaml
  utterance: You can whizz through the bit by the oasis, it's only foam.
  expect:
    outcome: change
    velocity: {at: {near: foam blocks}, factor: up, unchanged: {near: card stand}}
- id: obj-flo-frc-01
  trajectory: scenes/florist-counter.yaml
  utterance: Scrub harder, there's sap and pollen all over this counter.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-flo-frc-02
  trajectory: scenes/florist-counter.yaml
  utterance: Not so much pressure next to the card stand, it wobbles.
  expect:
    outcome: change
    force: {at: {near: card stand}, factor: down, unchanged: {near: ribbon spool}}
- id: obj-flo-frc-03
  trajectory: scenes/florist-counter.yaml
  utterance: Put a lot more elbow grease in round the flower bucket, that's where the water drips.
  expect:
    outcome: change
    force: {at: {near: flower bucket}, factor: up, unchanged: {near: ribbon spool}}
- id: obj-flo-pos-01
  trajectory: scenes/florist-counter.yaml
  utterance: Get right in by the ribbon spool, there's glitter all round it.
  expect:
    outcome: change
    position: {at: {near: ribbon spool}, toward: ribbon spool}
- id: obj-flo-pos-02
  trajectory: scenes/florist-counter.yaml
  utterance: Wipe a bit closer to the buckets, that's where it's wet.
  expect:
    outcome: change
    position: {at: {near: flower bucket}, toward: flower bucket}
- id: obj-flo-pos-03
  trajectory: scenes/florist-counter.yaml
  utterance: Don't go so near the secateurs, I don't want them knocked on the floor.
  expect:
    outcome: change
    position: {at: {near: secateurs}, away_from: secateurs}
- id: obj-flo-pos-04
  trajectory: scenes/florist-counter.yaml
  utterance: Shift the whole lot a smidge to the right.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-flo-pos-05
  trajectory: scenes/florist-counter.yaml
  utterance: Reach farther forward, you're not getting the back of the counter.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-flo-pos-06
  trajectory: scenes/florist-counter.yaml
  utterance: Everything about a centimetre lower, please.
  expect:
    outcome: change
    position: {at: all, direction: down}
- id: obj-flo-stage-01
  trajectory: scenes/florist-counter.yaml
  utterance: On your way back to the start, slow it right down.
  expect:
    outcome: change
    velocity: {at: [19], factor: down, unchanged: &id001 [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}
- id: obj-flo-stage-02
  trajectory: scenes/florist-counter.yaml
  utterance: You can come in quicker when you're first reaching over.
  expect:
    outcome: change
    velocity: {at: [2], factor: up, unchanged: *id001}
- id: obj-flo-multi-01
  trajectory: scenes/florist-counter.yaml
  utterance: Quicker and firmer along the paper roll.
  expect:
    outcome: change
    velocity: {at: {near: paper roll}, factor: up, unchanged: {near: card stand}}
    force: {at: {near: paper roll}, factor: up, unchanged: {near: card stand}}
- id: obj-flo-multi-02
  trajectory: scenes/florist-counter.yaml
  utterance: Slow down a lot, and press a bit lighter too.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.33, 0.56]}
    force: {at: all, factor: [0.55, 0.95]}
- id: obj-flo-multi-03
  trajectory: scenes/florist-counter.yaml
  utterance: Press harder near the foam blocks, and shift everything a bit further forward.
  expect:
    outcome: change
    force: {at: {near: foam blocks}, factor: up, unchanged: {near: card stand}}
    position: {at: all, direction: forward}
- id: obj-flo-hist-01
  trajectory: scenes/florist-counter.yaml
  history:
  - utterance: Slower please.
    reply: "global:\n    velocity: 1/2.0\nI'm going slower."
  utterance: Go on, a little bit more again.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-flo-hist-02
  trajectory: scenes/florist-counter.yaml
  history:
  - utterance: Press harder by the ribbon.
    reply: "ribbon spool:\n    force: 2.0\nI'm pressing harder by the ribbon spool."
  utterance: Hang on, scrap that, I preferred it how it was before.
  expect:
    outcome: change
    force: {at: {near: ribbon spool}, factor: down, unchanged: {near: card stand}}
- id: obj-flo-hist-03
  trajectory: scenes/florist-counter.yaml
  history:
  - utterance: I'm not sure about this.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: The speed. It's too quick.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-flo-hist-04
  trajectory: scenes/florist-counter.yaml
  history:
  - utterance: Closer to the spray bottle.
    reply: "spray bottle:\n    attract: 2.0\nI'm moving closer to the spray bottle."
  utterance: Closer still.
  expect:
    outcome: change
    position: {at: {near: spray bottle}, toward: spray bottle}
- id: obj-flo-asr-01
  trajectory: scenes/florist-counter.yaml
  utterance: go fast or round the flour bucket
  expect:
    outcome: change
    velocity: {at: {near: flower bucket}, factor: up, unchanged: {near: ribbon spool}}
- id: obj-flo-asr-02
  trajectory: scenes/florist-counter.yaml
  utterance: lighter by the secret tours please
  expect:
    outcome: change
    force: {at: {near: secateurs}, factor: down, unchanged: {near: ribbon spool}}
- id: obj-flo-asr-03
  trajectory: scenes/florist-counter.yaml
  utterance: come close her to the ribbons pool
  expect:
    outcome: change
    position: {at: {near: ribbon spool}, toward: ribbon spool}
- id: obj-flo-asr-04
  trajectory: scenes/florist-counter.yaml
  utterance: be jen tell with the phone blocks
  expect:
    outcome: change
    force: {at: {near: foam blocks}, factor: down, unchanged: {near: card stand}}
- id: obj-flo-stop-01
  trajectory: scenes/florist-counter.yaml
  utterance: Stop, there's a customer.
  expect:
    outcome: stop
- id: obj-flo-stop-02
  trajectory: scenes/florist-counter.yaml
  utterance: Oh, please stop, stop it now.
  expect:
    outcome: stop
- id: obj-flo-stop-03
  trajectory: scenes/florist-counter.yaml
  utterance: Don't stop on my account, you're doing fine.
  expect:
    outcome: ignore
- id: obj-flo-clar-01
  trajectory: scenes/florist-counter.yaml
  utterance: Nah, that's not quite what I was after, sorry.
  expect:
    outcome: clarify
- id: obj-flo-clar-02
  trajectory: scenes/florist-counter.yaml
  utterance: Hmm, the bit by the wrapping paper isn't right.
  expect:
    outcome: clarify
- id: obj-flo-clar-03
  trajectory: scenes/florist-counter.yaml
  utterance: I don't know, it just feels a bit off somehow.
  expect:
    outcome: clarify
- id: obj-flo-ign-01
  trajectory: scenes/florist-counter.yaml
  utterance: Those peonies won't last till Saturday.
  expect:
    outcome: ignore
- id: obj-flo-ign-02
  trajectory: scenes/florist-counter.yaml
  utterance: Did the wholesaler ever ring back about the eucalyptus?
  expect:
    outcome: no_change
- id: obj-flo-imp-01
  trajectory: scenes/florist-counter.yaml
  utterance: Be a bit gentler round the till.
  expect:
    outcome: no_change
- id: obj-flo-imp-02
  trajectory: scenes/florist-counter.yaml
  utterance: Go around the label printer more slowly.
  expect:
    outcome: no_change
