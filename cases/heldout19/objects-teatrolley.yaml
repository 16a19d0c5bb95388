# cases/heldout19: held-back set, never tune on it (see README.md)
cases:
- id: obj-tea-vel-tad-01
  trajectory: scenes/tea-trolley.yaml
  utterance: Slow it down a tad, it looks a bit frantic from here.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-tea-vel-triple-02
  trajectory: scenes/tea-trolley.yaml
  utterance: Can you go three times as fast? We've the lounge to do after this.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.4, 3.0]
- id: obj-tea-vel-jug-03
  trajectory: scenes/tea-trolley.yaml
  utterance: Take it slower past the milk jug, it's full to the brim.
  expect:
    outcome: change
    velocity:
      at: {near: milk jug}
      factor: down
      unchanged: {near: sugar bowl}
- id: obj-tea-frc-scrub-04
  trajectory: scenes/tea-trolley.yaml
  utterance: Scrub a lot harder, there's dried-on tea rings all over it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: obj-tea-frc-fartoo-05
  trajectory: scenes/tea-trolley.yaml
  utterance: That's far too much pressure for a flimsy old trolley, go lighter.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-tea-frc-cups-06
  trajectory: scenes/tea-trolley.yaml
  utterance: Softer by the stack of cups, they rattle every time you go by.
  expect:
    outcome: change
    force:
      at: {near: stack of cups}
      factor: down
      unchanged: {near: sugar bowl}
- id: obj-tea-frc-tin-07
  trajectory: scenes/tea-trolley.yaml
  utterance: Give the bit round the biscuit tin a good firm scrub, that's where the crumbs get stuck.
  expect:
    outcome: change
    force:
      at: {near: biscuit tin}
      factor: up
      unchanged: {near: teapot}
- id: obj-tea-pos-sugar-08
  trajectory: scenes/tea-trolley.yaml
  utterance: Get in closer round the sugar bowl, it's all sticky there.
  expect:
    outcome: change
    position:
      at: {near: sugar bowl}
      toward: sugar bowl
- id: obj-tea-pos-jug-09
  trajectory: scenes/tea-trolley.yaml
  utterance: Mind the milk jug! Give it a wider berth, would you.
  expect:
    outcome: change
    position:
      at: {near: milk jug}
      away_from: milk jug
- id: obj-tea-pos-cups-10
  trajectory: scenes/tea-trolley.yaml
  utterance: Not so near the cups, you'll have the whole lot over.
  expect:
    outcome: change
    position:
      at: {near: stack of cups}
      away_from: stack of cups
- id: obj-tea-dir-right-11
  trajectory: scenes/tea-trolley.yaml
  utterance: Shuffle over to the right a little bit.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-tea-dir-farend-12
  trajectory: scenes/tea-trolley.yaml
  utterance: Can you work a bit further forward, towards the far end?
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-tea-dir-up-13
  trajectory: scenes/tea-trolley.yaml
  utterance: Come up a smidge higher, you're catching the lip of the tray.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-tea-stage-in-14
  trajectory: scenes/tea-trolley.yaml
  utterance: Come at the trolley a bit slower, you gave me a fright just then.
  expect:
    outcome: change
    velocity:
      at: &id002 [1, 2]
      factor: [0.6, 0.95]
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
- id: obj-tea-stage-out-15
  trajectory: scenes/tea-trolley.yaml
  utterance: When you're finished, hurry off out of the way, I need to push it through to the lounge.
  expect:
    outcome: change
    velocity:
      at: [16, 17]
      factor: up
      unchanged: *id001
- id: obj-tea-multi-fastfirm-16
  trajectory: scenes/tea-trolley.yaml
  utterance: Faster and a bit firmer, we haven't got all day.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-tea-multi-potjug-17
  trajectory: scenes/tea-trolley.yaml
  utterance: Ease off the pressure round the teapot and keep away from the milk jug.
  expect:
    outcome: change
    force:
      at: {near: teapot}
      factor: down
      unchanged: {near: biscuit tin}
    position:
      at: {near: milk jug}
      away_from: milk jug
- id: obj-tea-multi-ingentle-18
  trajectory: scenes/tea-trolley.yaml
  utterance: Quicker on the way in, and go gentler on the tray itself.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: up
      unchanged: *id001
    force:
      at: *id001
      factor: down
- id: obj-tea-hist-more-19
  trajectory: scenes/tea-trolley.yaml
  history:
  - utterance: Press a bit harder.
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: More, it's still not shifting the stains.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-tea-hist-otherway-20
  trajectory: scenes/tea-trolley.yaml
  history:
  - utterance: Go nearer the teapot.
    reply: "teapot:\n    attract: 2.0\nI'm going nearer the teapot."
  utterance: No, the other way, you're nearly knocking it!
  expect:
    outcome: change
    position:
      at: {near: teapot}
      away_from: teapot
- id: obj-tea-hist-forget-21
  trajectory: scenes/tea-trolley.yaml
  history:
  - utterance: Go slower round the stack of cups.
    reply: "stack of cups:\n    velocity: 1/2.0\nI'm going slower around the stack of cups."
  utterance: Actually, forget that, go back to your normal speed there.
  expect:
    outcome: change
    velocity:
      at: {near: stack of cups}
      factor: up
      unchanged: {near: sugar bowl}
- id: obj-tea-hist-answer-22
  trajectory: scenes/tea-trolley.yaml
  history:
  - utterance: It's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: The speed, it's all a bit of a rush.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-tea-asr-sugar-23
  trajectory: scenes/tea-trolley.yaml
  utterance: go slower buy the sugar bowel
  expect:
    outcome: change
    velocity:
      at: {near: sugar bowl}
      factor: down
      unchanged: {near: milk jug}
- id: obj-tea-asr-jug-24
  trajectory: scenes/tea-trolley.yaml
  utterance: keep away from the milk jog please
  expect:
    outcome: change
    position:
      at: {near: milk jug}
      away_from: milk jug
- id: obj-tea-asr-harder-25
  trajectory: scenes/tea-trolley.yaml
  utterance: press hard her on the tray its still sticky
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-tea-asr-tin-26
  trajectory: scenes/tea-trolley.yaml
  utterance: can you get closer to the biscuit ten
  expect:
    outcome: change
    position:
      at: {near: biscuit tin}
      toward: biscuit tin
- id: obj-tea-stop-hearingaid-27
  trajectory: scenes/tea-trolley.yaml
  utterance: Stop! There's somebody's hearing aid on the trolley!
  expect: {outcome: stop}
- id: obj-tea-stop-thatlldo-28
  trajectory: scenes/tea-trolley.yaml
  utterance: Right, that'll do, stop now please.
  expect: {outcome: stop}
- id: obj-tea-stop-dawdle-29
  trajectory: scenes/tea-trolley.yaml
  utterance: Stop dawdling, love, it's only a tea trolley.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-tea-stop-leaning-30
  trajectory: scenes/tea-trolley.yaml
  utterance: Can you stop leaning on it so heavily? The wheels are creaking.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-tea-clar-notkeen-31
  trajectory: scenes/tea-trolley.yaml
  utterance: Ooh, I'm not so keen on that, pet.
  expect: {outcome: clarify}
- id: obj-tea-clar-teapot-32
  trajectory: scenes/tea-trolley.yaml
  utterance: That's not right, near the teapot.
  expect: {outcome: clarify}
- id: obj-tea-ign-sugar-33
  trajectory: scenes/tea-trolley.yaml
  utterance: Who's having sugar in their tea this afternoon?
  expect: {outcome: ignore}
- id: obj-tea-ign-biscuits-34
  trajectory: scenes/tea-trolley.yaml
  utterance: These new custard creams are lovely, aren't they?
  expect: {outcome: ignore}
- id: obj-tea-imp-warm-35
  trajectory: scenes/tea-trolley.yaml
  utterance: Could you warm the teapot up while you're over there?
  expect: {outcome: no_change}
- id: obj-tea-imp-cakestand-36
  trajectory: scenes/tea-trolley.yaml
  utterance: Wipe round the cake stand as well, it's covered in crumbs.
  expect: {outcome: no_change}
