# cases/heldout37: held-back set, never tune on it (see README.md)
cases:
- id: obj-rcp-vel-01
  trajectory: scenes/reception-desk.yaml
  utterance: Crikey, you're rushing, take it steady.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-rcp-vel-02
  trajectory: scenes/reception-desk.yaml
  utterance: We've got a coach party checking in any minute, could you get a move on?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-rcp-vel-03
  trajectory: scenes/reception-desk.yaml
  utterance: Go a touch quicker past the visitor book.
  expect:
    outcome: change
    velocity:
      at: {near: visitor book}
      factor: up
      unchanged: {near: desk bell}
- id: obj-rcp-vel-04
  trajectory: scenes/reception-desk.yaml
  utterance: Can you halve your speed on this counter?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.47, 0.53]
- id: obj-rcp-frc-01
  trajectory: scenes/reception-desk.yaml
  utterance: You're pressing way too hard, the varnish will come off.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-rcp-frc-02
  trajectory: scenes/reception-desk.yaml
  utterance: There's a sticky ring by the pen pot, give it more pressure there.
  expect:
    outcome: change
    force:
      at: {near: pen pot}
      factor: up
      unchanged: {near: desk bell}
- id: obj-rcp-frc-03
  trajectory: scenes/reception-desk.yaml
  utterance: A little firmer, if you don't mind.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-rcp-pos-01
  trajectory: scenes/reception-desk.yaml
  utterance: Keep well clear of the leaflet stand, it topples over if you breathe on it.
  expect:
    outcome: change
    position:
      at: {near: leaflet stand}
      away_from: leaflet stand
- id: obj-rcp-pos-02
  trajectory: scenes/reception-desk.yaml
  utterance: Could you get right in next to the card machine? That's where everyone leans.
  expect:
    outcome: change
    position:
      at: {near: card machine}
      toward: card machine
- id: obj-rcp-pos-03
  trajectory: scenes/reception-desk.yaml
  utterance: Shuffle over to the right a bit, you're missing the end by the lift.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-rcp-pos-04
  trajectory: scenes/reception-desk.yaml
  utterance: Not so close to the telephone, you'll knock the receiver off.
  expect:
    outcome: change
    position:
      at: {near: telephone}
      away_from: telephone
- id: obj-rcp-pos-05
  trajectory: scenes/reception-desk.yaml
  utterance: Go a bit further forward, you're not reaching the back of the counter.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-rcp-pos-06
  trajectory: scenes/reception-desk.yaml
  utterance: Edge a bit nearer the desk bell, there's fingerprints all round it.
  expect:
    outcome: change
    position:
      at: {near: desk bell}
      toward: desk bell
- id: obj-rcp-stage-01
  trajectory: scenes/reception-desk.yaml
  utterance: On your way in, go a bit slower, there are guests about.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
- id: obj-rcp-stage-02
  trajectory: scenes/reception-desk.yaml
  utterance: When you're done and pulling away, speed it up.
  expect:
    outcome: change
    velocity:
      at: [19, 20]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
- id: obj-rcp-multi-01
  trajectory: scenes/reception-desk.yaml
  utterance: Faster and lighter, it's only dust.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}
- id: obj-rcp-multi-02
  trajectory: scenes/reception-desk.yaml
  utterance: Slow down near the desk bell and keep away from the leaflet stand.
  expect:
    outcome: change
    velocity:
      at: {near: desk bell}
      factor: down
      unchanged: {near: visitor book}
    position:
      at: {near: leaflet stand}
      away_from: leaflet stand
- id: obj-rcp-multi-03
  trajectory: scenes/reception-desk.yaml
  utterance: Give it double the pressure but go at half the speed.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
    velocity:
      at: all
      factor: [0.47, 0.53]
- id: obj-rcp-hist-01
  trajectory: scenes/reception-desk.yaml
  history:
  - {utterance: A bit faster., reply: "global:\n    velocity: 1.3\nI'm going a little faster."}
  utterance: A bit more than that, please.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-rcp-hist-02
  trajectory: scenes/reception-desk.yaml
  history:
  - {utterance: Get closer to the card machine., reply: "card machine:\n    attract: 2.0\nI'll move closer to the card machine."}
  utterance: Hmm, undo that.
  expect:
    outcome: change
    position:
      at: {near: card machine}
      away_from: card machine
- id: obj-rcp-hist-03
  trajectory: scenes/reception-desk.yaml
  history:
  - {utterance: Not like that., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's the speed, it's making me nervous.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-rcp-hist-04
  trajectory: scenes/reception-desk.yaml
  history:
  - {utterance: Move a bit to the right., reply: "global:\n    shift:\n        right: 0.02\nI'm moving a bit to the right."}
  utterance: A smidge further.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-rcp-asr-01
  trajectory: scenes/reception-desk.yaml
  utterance: whipe slower round the visit her book
  expect:
    outcome: change
    velocity:
      at: {near: visitor book}
      factor: down
      unchanged: {near: desk bell}
- id: obj-rcp-asr-02
  trajectory: scenes/reception-desk.yaml
  utterance: less pleasure please it's only a desk
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-rcp-asr-03
  trajectory: scenes/reception-desk.yaml
  utterance: not so near the pen plot
  expect:
    outcome: change
    position:
      at: {near: pen pot}
      away_from: pen pot
- id: obj-rcp-asr-04
  trajectory: scenes/reception-desk.yaml
  utterance: go fast her by the desk belle
  expect:
    outcome: change
    velocity:
      at: {near: desk bell}
      factor: up
      unchanged: {near: visitor book}
- id: obj-rcp-stop-01
  trajectory: scenes/reception-desk.yaml
  utterance: Stop, stop, there's a guest's wallet on there.
  expect: {outcome: stop}
- id: obj-rcp-stop-02
  trajectory: scenes/reception-desk.yaml
  utterance: Can you stop please, the manager's coming over.
  expect: {outcome: stop}
- id: obj-rcp-stop-03
  trajectory: scenes/reception-desk.yaml
  utterance: Stop going so near the telephone.
  expect:
    outcome: change
    position:
      at: {near: telephone}
      away_from: telephone
- id: obj-rcp-clar-01
  trajectory: scenes/reception-desk.yaml
  utterance: Ooh, that wasn't what I pictured for the front desk.
  expect: {outcome: clarify}
- id: obj-rcp-clar-02
  trajectory: scenes/reception-desk.yaml
  utterance: Something's not right around the visitor book.
  expect: {outcome: clarify}
- id: obj-rcp-clar-03
  trajectory: scenes/reception-desk.yaml
  utterance: Erm, can you do it differently?
  expect: {outcome: clarify}
- id: obj-rcp-ign-01
  trajectory: scenes/reception-desk.yaml
  utterance: Room twelve still hasn't checked out, has it?
  expect: {outcome: ignore}
- id: obj-rcp-ign-02
  trajectory: scenes/reception-desk.yaml
  utterance: Morning, Sandra! Good weekend?
  expect: {outcome: ignore}
- id: obj-rcp-imp-01
  trajectory: scenes/reception-desk.yaml
  utterance: Wipe round the key card holder extra carefully.
  expect: {outcome: no_change}
- id: obj-rcp-imp-02
  trajectory: scenes/reception-desk.yaml
  utterance: Slow down by the fruit bowl.
  expect: {outcome: no_change}
