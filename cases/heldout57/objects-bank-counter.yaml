# cases/heldout57: held-back set, never tune on it (see README.md)
cases:
- id: obj-bnk-vel-01
  trajectory: scenes/bank-counter.yaml
  utterance: We've got a queue building, can you speed up?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-bnk-vel-02
  trajectory: scenes/bank-counter.yaml
  utterance: Half speed round the card reader, it's a bit loose on its stand.
  expect:
    outcome: change
    velocity:
      at: {near: card reader}
      factor: down
      unchanged: [7, 8, 13, 14, 23, 24]
- id: obj-bnk-vel-03
  trajectory: scenes/bank-counter.yaml
  utterance: Just slightly slower, I'd like to keep an eye on it.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.6, 0.95]}
- id: obj-bnk-vel-04
  trajectory: scenes/bank-counter.yaml
  utterance: You can go twice as fast, honestly.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.9, 2.1]}
- id: obj-bnk-frc-01
  trajectory: scenes/bank-counter.yaml
  utterance: Lighter touch, please, that counter top marks easily.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-bnk-frc-02
  trajectory: scenes/bank-counter.yaml
  utterance: Scrub a lot harder round the coin tray, it's filthy from all the change.
  expect:
    outcome: change
    force:
      at: {near: coin tray}
      factor: up
      unchanged: [4, 5, 19, 20, 23, 24]
- id: obj-bnk-frc-03
  trajectory: scenes/bank-counter.yaml
  utterance: Put about fifty percent more pressure on.
  expect:
    outcome: change
    force: {at: all, factor: [1.4, 1.6]}
- id: obj-bnk-pos-01
  trajectory: scenes/bank-counter.yaml
  utterance: Go tight round the bottom of the leaflet stand, the dust gathers there.
  expect:
    outcome: change
    position:
      at: {near: leaflet stand}
      toward: leaflet stand
- id: obj-bnk-pos-02
  trajectory: scenes/bank-counter.yaml
  utterance: Not so close to the hand gel, you'll knock it flying.
  expect:
    outcome: change
    position:
      at: {near: hand sanitiser}
      away_from: hand sanitiser
- id: obj-bnk-pos-03
  trajectory: scenes/bank-counter.yaml
  utterance: Keep your distance from the bell, or it'll ding every time you pass.
  expect:
    outcome: change
    position:
      at: {near: desk bell}
      away_from: desk bell
- id: obj-bnk-pos-04
  trajectory: scenes/bank-counter.yaml
  utterance: Budge over to the right a little.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-bnk-pos-05
  trajectory: scenes/bank-counter.yaml
  utterance: Work a bit nearer my side of the counter, you're too far over on the customer side.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-bnk-pos-06
  trajectory: scenes/bank-counter.yaml
  utterance: Get in closer to the paying-in slips, there's a coffee ring next to them.
  expect:
    outcome: change
    position:
      at: {near: paying-in slips}
      toward: paying-in slips
- id: obj-bnk-stage-01
  trajectory: scenes/bank-counter.yaml
  utterance: When you're lifting off at the end, go a bit slower so it doesn't drip.
  expect:
    outcome: change
    velocity: {at: [28], factor: [0.5, 0.95], unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18,
        19, 20, 21, 22, 23, 24]}
- id: obj-bnk-stage-02
  trajectory: scenes/bank-counter.yaml
  utterance: Come in faster at the start, it's only the wiping that needs care.
  expect:
    outcome: change
    velocity: {at: [1, 2], factor: up, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21,
        22, 23, 24, 25, 26]}
- id: obj-bnk-multi-01
  trajectory: scenes/bank-counter.yaml
  utterance: Faster and firmer, please, we open in five minutes.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: obj-bnk-multi-02
  trajectory: scenes/bank-counter.yaml
  utterance: Steer clear of the card reader and go slower overall.
  expect:
    outcome: change
    position:
      at: {near: card reader}
      away_from: card reader
    velocity: {at: all, factor: down}
- id: obj-bnk-multi-03
  trajectory: scenes/bank-counter.yaml
  utterance: Gentler by the bell, and shift a bit more to the left.
  expect:
    outcome: change
    force:
      at: {near: desk bell}
      factor: down
      unchanged: [4, 5, 19, 20, 23, 24]
    position: {at: all, direction: left}
- id: obj-bnk-hist-01
  trajectory: scenes/bank-counter.yaml
  history:
  - utterance: Go a little faster.
    reply: "global:\n    velocity: 1.3\nI'm going a little faster."
  utterance: Bit more again, please, we're busy.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.8]}
- id: obj-bnk-hist-02
  trajectory: scenes/bank-counter.yaml
  history:
  - utterance: Be gentler near the card reader.
    reply: "card reader:\n    force: 1/2.0\nI'll be gentler at the card reader."
  utterance: No, sorry, I meant the coin tray.
  expect:
    outcome: change
    force:
      at: {near: coin tray}
      factor: down
      unchanged: [13, 14, 23, 24]
- id: obj-bnk-hist-03
  trajectory: scenes/bank-counter.yaml
  history:
  - utterance: Keep away from the leaflets.
    reply: "leaflet stand:\n    attract: 1/2.0\nI'll keep away from the leaflet stand."
  utterance: Forget that, it was fine where it was.
  expect:
    outcome: change
    position:
      at: {closest: leaflet stand, count: 2}
      toward: leaflet stand
- id: obj-bnk-hist-04
  trajectory: scenes/bank-counter.yaml
  history:
  - utterance: That's a bit much, isn't it?
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: The pressure. Ease it right off.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-bnk-asr-01
  trajectory: scenes/bank-counter.yaml
  utterance: go slower near the hand sanitize her
  expect:
    outcome: change
    velocity:
      at: {near: hand sanitiser}
      factor: down
      unchanged: [7, 8, 10, 11, 13, 14]
- id: obj-bnk-asr-02
  trajectory: scenes/bank-counter.yaml
  utterance: be more jen tell with the cord reader
  expect:
    outcome: change
    force:
      at: {near: card reader}
      factor: down
      unchanged: [7, 8, 13, 14, 23, 24]
- id: obj-bnk-asr-03
  trajectory: scenes/bank-counter.yaml
  utterance: keep off the corn tray please
  expect:
    outcome: change
    position:
      at: {near: coin tray}
      away_from: coin tray
- id: obj-bnk-asr-04
  trajectory: scenes/bank-counter.yaml
  utterance: fast or please were running late
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-bnk-stop-01
  trajectory: scenes/bank-counter.yaml
  utterance: Stop, stop, there's a customer's card still in the reader!
  expect: {outcome: stop}
- id: obj-bnk-stop-02
  trajectory: scenes/bank-counter.yaml
  utterance: Could you stop for a second, please.
  expect: {outcome: stop}
- id: obj-bnk-stop-03
  trajectory: scenes/bank-counter.yaml
  utterance: Stop pressing down so hard on the slips, they're crumpling.
  expect:
    outcome: change
    force:
      at: {near: paying-in slips}
      factor: down
      unchanged: [4, 5, 7, 8, 19, 20, 23, 24]
- id: obj-bnk-clar-01
  trajectory: scenes/bank-counter.yaml
  utterance: Erm, that doesn't look right to me.
  expect: {outcome: clarify}
- id: obj-bnk-clar-02
  trajectory: scenes/bank-counter.yaml
  utterance: Not like that round the sanitiser.
  expect: {outcome: clarify}
- id: obj-bnk-clar-03
  trajectory: scenes/bank-counter.yaml
  utterance: Hmm. Can you do it differently?
  expect: {outcome: clarify}
- id: obj-bnk-ign-01
  trajectory: scenes/bank-counter.yaml
  utterance: Morning, Priya, did you have a nice weekend?
  expect: {outcome: ignore}
- id: obj-bnk-ign-02
  trajectory: scenes/bank-counter.yaml
  utterance: These new pens are rubbish, they've all run dry.
  expect: {outcome: no_change}
- id: obj-bnk-imp-01
  trajectory: scenes/bank-counter.yaml
  utterance: Be careful near the cash drawer.
  expect: {outcome: no_change}
- id: obj-bnk-imp-02
  trajectory: scenes/bank-counter.yaml
  utterance: Can you give the glass screen a wipe as well?
  expect: {outcome: no_change}
