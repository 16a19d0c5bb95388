# cases/heldout61: held-back set, never tune on it (see README.md)
cases:
- id: obj-brb-vel-01
  trajectory: scenes/barber-counter.yaml
  utterance: Pick up the pace, mate, I've got a skin fade booked in five minutes.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-brb-vel-02
  trajectory: scenes/barber-counter.yaml
  utterance: Just a shade slower, you're sending hair back onto the chair.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-brb-vel-03
  trajectory: scenes/barber-counter.yaml
  utterance: Go steady past the aftershave, those bottles are glass.
  expect:
    outcome: change
    velocity:
      at: {near: aftershave bottles}
      factor: down
      unchanged: {near: hair dryer}
- id: obj-brb-vel-04
  trajectory: scenes/barber-counter.yaml
  utterance: Knock the speed down by half, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-brb-frc-01
  trajectory: scenes/barber-counter.yaml
  utterance: You can lean on it a bit more, the clippings are stuck in the grain.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: obj-brb-frc-02
  trajectory: scenes/barber-counter.yaml
  utterance: A much lighter touch near the clippers, the charging lead's loose.
  expect:
    outcome: change
    force:
      at: {near: clipper stand}
      factor: down
      unchanged: {near: hair dryer}
- id: obj-brb-frc-03
  trajectory: scenes/barber-counter.yaml
  utterance: Brush twice as hard, it's not shifting a thing.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 2.2]
- id: obj-brb-pos-01
  trajectory: scenes/barber-counter.yaml
  utterance: Get in tighter round the towels, there's loads caught under the edge.
  expect:
    outcome: change
    position:
      at: {near: stack of towels}
      toward: stack of towels
- id: obj-brb-pos-02
  trajectory: scenes/barber-counter.yaml
  utterance: Give the hair dryer a wide berth, it's still hot.
  expect:
    outcome: change
    position:
      at: {near: hair dryer}
      away_from: hair dryer
- id: obj-brb-pos-03
  trajectory: scenes/barber-counter.yaml
  utterance: Everything a couple of centimetres further back towards me, please.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-brb-pos-04
  trajectory: scenes/barber-counter.yaml
  utterance: Raise the brush up a touch all the way along, it's catching the lip of the counter.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-brb-pos-05
  trajectory: scenes/barber-counter.yaml
  utterance: Drop the whole brushing path down a centimetre or so.
  expect:
    outcome: change
    position: {at: all, direction: down}
- id: obj-brb-pos-06
  trajectory: scenes/barber-counter.yaml
  utterance: Go nearer the spray bottle, there's a little pile of hair round its base.
  expect:
    outcome: change
    position:
      at: {near: spray bottle}
      toward: spray bottle
- id: obj-brb-stage-01
  trajectory: scenes/barber-counter.yaml
  utterance: Be a bit snappier coming over to the counter.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [6, 7, 8, 18, 19, 20]
- id: obj-brb-stage-02
  trajectory: scenes/barber-counter.yaml
  utterance: Take your time pulling away afterwards, no need to rush off.
  expect:
    outcome: change
    velocity:
      at: [25, 26]
      factor: down
      unchanged: [6, 7, 8, 18, 19, 20]
- id: obj-brb-multi-01
  trajectory: scenes/barber-counter.yaml
  utterance: Slow right down and go lighter, it's scattering everywhere.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-brb-multi-02
  trajectory: scenes/barber-counter.yaml
  utterance: Quicker along the counter, but keep well away from the comb jar.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: comb jar}
      away_from: comb jar
- id: obj-brb-multi-03
  trajectory: scenes/barber-counter.yaml
  utterance: Harder by the stack of towels and slower by the aftershave bottles.
  expect:
    outcome: change
    force:
      at: {near: stack of towels}
      factor: up
      unchanged: {near: aftershave bottles}
    velocity:
      at: {near: aftershave bottles}
      factor: down
      unchanged: {near: stack of towels}
- id: obj-brb-hist-01
  trajectory: scenes/barber-counter.yaml
  history:
  - utterance: Go gentler.
    reply: "global:\n    force: 1/2.0\nI'm being gentler."
  utterance: Even gentler than that, it's only hair.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-brb-hist-02
  trajectory: scenes/barber-counter.yaml
  history:
  - utterance: Slow down near the hair dryer.
    reply: "hair dryer:\n    velocity: 1/2.0\nI'm slowing down near the hair dryer."
  utterance: Sorry, I meant the clipper stand, not the dryer.
  expect:
    outcome: change
    velocity:
      at: {near: clipper stand}
      factor: down
- id: obj-brb-hist-03
  trajectory: scenes/barber-counter.yaml
  history:
  - utterance: Not like that by the towels.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the stack of towels?"
  utterance: Push a bit harder there, the hair's really ground in.
  expect:
    outcome: change
    force:
      at: {near: stack of towels}
      factor: up
      unchanged: {near: aftershave bottles}
- id: obj-brb-hist-04
  trajectory: scenes/barber-counter.yaml
  history:
  - utterance: Move over to my right a bit.
    reply: "global:\n    shift:\n        right: 0.03\nI'm moving a bit to your right."
  utterance: Bit further over still, you're not quite at the edge.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-brb-asr-01
  trajectory: scenes/barber-counter.yaml
  utterance: Keep away from the calm jar.
  expect:
    outcome: change
    position:
      at: {near: comb jar}
      away_from: comb jar
- id: obj-brb-asr-02
  trajectory: scenes/barber-counter.yaml
  utterance: Slow down by the clip a stand.
  expect:
    outcome: change
    velocity:
      at: {near: clipper stand}
      factor: down
      unchanged: {near: hair dryer}
- id: obj-brb-asr-03
  trajectory: scenes/barber-counter.yaml
  utterance: Push hard or on the counter, it's not lifting the hair.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-brb-asr-04
  trajectory: scenes/barber-counter.yaml
  utterance: Get closer to the stack of trowels.
  expect:
    outcome: change
    position:
      at: {near: stack of towels}
      toward: stack of towels
- id: obj-brb-stop-01
  trajectory: scenes/barber-counter.yaml
  utterance: Stop! There's a customer's phone on the counter.
  expect: {outcome: stop}
- id: obj-brb-stop-02
  trajectory: scenes/barber-counter.yaml
  utterance: Hang on, stop the brush for a second.
  expect: {outcome: stop}
- id: obj-brb-stop-03
  trajectory: scenes/barber-counter.yaml
  utterance: Stop going so fast round the spray bottle.
  expect:
    outcome: change
    velocity:
      at: {near: spray bottle}
      factor: down
      unchanged: {near: hair dryer}
- id: obj-brb-clar-01
  trajectory: scenes/barber-counter.yaml
  utterance: Hmm, I'm not keen on how that's going, pal.
  expect: {outcome: clarify}
- id: obj-brb-clar-02
  trajectory: scenes/barber-counter.yaml
  utterance: That's not quite it round the clipper stand.
  expect: {outcome: clarify}
- id: obj-brb-clar-03
  trajectory: scenes/barber-counter.yaml
  utterance: Eh, that's not doing it for me, chief.
  expect: {outcome: clarify}
- id: obj-brb-ign-01
  trajectory: scenes/barber-counter.yaml
  utterance: Right, who's next in the chair?
  expect: {outcome: ignore}
- id: obj-brb-ign-02
  trajectory: scenes/barber-counter.yaml
  utterance: Lovely weather for it, you going to the match on Saturday?
  expect: {outcome: no_change}
- id: obj-brb-imp-01
  trajectory: scenes/barber-counter.yaml
  utterance: Go slowly round the cash register.
  expect: {outcome: no_change}
- id: obj-brb-imp-02
  trajectory: scenes/barber-counter.yaml
  utterance: Stay well clear of the neck duster.
  expect: {outcome: no_change}
