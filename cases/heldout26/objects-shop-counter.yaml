# cases/heldout26: held-back set, never tune on it (see README.md)
cases:
- id: obj-shp-vel-01
  trajectory: scenes/shop-counter.yaml
  utterance: Could you get a wriggle on? I open up in ten minutes.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-shp-vel-02
  trajectory: scenes/shop-counter.yaml
  utterance: Take about a third off your speed, would you, it makes me nervous watching.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.72]
- id: obj-shp-vel-03
  trajectory: scenes/shop-counter.yaml
  utterance: Take it slower when you go round the card machine, I don't want it knocked off the counter.
  expect:
    outcome: change
    velocity:
      at: {near: card machine}
      factor: down
      unchanged: {near: charity tin}
- id: obj-shp-frc-01
  trajectory: scenes/shop-counter.yaml
  utterance: Put a bit more elbow grease into it, there's sticky rings all over this glass.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-shp-frc-02
  trajectory: scenes/shop-counter.yaml
  utterance: Go easy on the pressure, love, it's only glass.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-shp-frc-03
  trajectory: scenes/shop-counter.yaml
  utterance: Can you scrub a bit harder round the sweet jar? The little ones leave sticky handprints all over there.
  expect:
    outcome: change
    force:
      at: {near: sweet jar}
      factor: up
      unchanged: {near: card machine}
- id: obj-shp-pos-01
  trajectory: scenes/shop-counter.yaml
  utterance: Get right in close to the till, the dust collects all round its base.
  expect:
    outcome: change
    position:
      at: {near: till}
      toward: till
- id: obj-shp-pos-02
  trajectory: scenes/shop-counter.yaml
  utterance: You're hardly getting anywhere near the charity tin, go in nearer to it.
  expect:
    outcome: change
    position:
      at: {near: charity tin}
      toward: charity tin
- id: obj-shp-pos-03
  trajectory: scenes/shop-counter.yaml
  utterance: Keep well clear of the newspapers, I don't want the fronts smudged.
  expect:
    outcome: change
    position:
      at: {near: newspapers}
      away_from: newspapers
- id: obj-shp-pos-04
  trajectory: scenes/shop-counter.yaml
  utterance: Mind the sweet jar, you nearly had it over. Give it a wider berth.
  expect:
    outcome: change
    position:
      at: {near: sweet jar}
      away_from: sweet jar
- id: obj-shp-dir-01
  trajectory: scenes/shop-counter.yaml
  utterance: Shift the whole thing a couple of inches to the left.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-shp-dir-02
  trajectory: scenes/shop-counter.yaml
  utterance: Reach a bit further forward, you're missing the far edge of the glass.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-shp-dir-03
  trajectory: scenes/shop-counter.yaml
  utterance: Bring it back a touch nearer my side of the counter, you keep missing the strip in front of me.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-shp-stage-01
  trajectory: scenes/shop-counter.yaml
  utterance: When you swing in at the start, come in slower, you gave me a proper fright just now.
  expect:
    outcome: change
    velocity:
      at: &id001 [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]
- id: obj-shp-stage-02
  trajectory: scenes/shop-counter.yaml
  utterance: On your way back out you can go quicker, there's nothing left to knock into.
  expect:
    outcome: change
    velocity:
      at: [24, 25]
      factor: up
      unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
- id: obj-shp-stage-03
  trajectory: scenes/shop-counter.yaml
  utterance: You can hurry the bit where you come over to the counter, the wiping itself is fine as it is.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]
- id: obj-shp-multi-01
  trajectory: scenes/shop-counter.yaml
  utterance: Slower and a lot gentler, please, this glass scratches if you so much as look at it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-shp-multi-02
  trajectory: scenes/shop-counter.yaml
  utterance: Go faster overall, but ease off the pressure next to the card machine.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: card machine}
      factor: down
      unchanged: {near: newspapers}
- id: obj-shp-multi-03
  trajectory: scenes/shop-counter.yaml
  utterance: Speed up a little bit and stay clear of the charity tin, it rattles when you catch it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    position:
      at: {near: charity tin}
      away_from: charity tin
- id: obj-shp-hist-01
  trajectory: scenes/shop-counter.yaml
  history:
  - {utterance: Be gentler on the glass., reply: "global:\n    force: 1/2.0\nI'm pressing more gently."}
  utterance: Even softer than that, if you can.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-shp-hist-02
  trajectory: scenes/shop-counter.yaml
  history:
  - {utterance: Slow down near the till., reply: "till:\n    velocity: 1/2.0\nI'll slow down near the till."}
  utterance: Sorry, I meant the sweet jar, not the till.
  expect:
    outcome: change
    velocity:
      at: {near: sweet jar}
      factor: down
      unchanged: {near: card machine}
- id: obj-shp-hist-03
  trajectory: scenes/shop-counter.yaml
  history:
  - {utterance: Go quicker., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Hmm, no, put it back the way it was before.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-shp-hist-04
  trajectory: scenes/shop-counter.yaml
  history:
  - {utterance: That's not how I like it done round the card machine., reply: "global:\n    clarification: true\n\
      What would you like me to change around the card machine?"}
  utterance: Just don't lean on it so much there.
  expect:
    outcome: change
    force:
      at: {near: card machine}
      factor: down
      unchanged: {near: charity tin}
- id: obj-shp-asr-01
  trajectory: scenes/shop-counter.yaml
  utterance: slow down buy the car machine
  expect:
    outcome: change
    velocity:
      at: {near: card machine}
      factor: down
      unchanged: {near: newspapers}
- id: obj-shp-asr-02
  trajectory: scenes/shop-counter.yaml
  utterance: scrub harder by the suite jar please
  expect:
    outcome: change
    force:
      at: {near: sweet jar}
      factor: up
      unchanged: {near: till}
- id: obj-shp-asr-03
  trajectory: scenes/shop-counter.yaml
  utterance: keep back from the cherry tea tin
  expect:
    outcome: change
    position:
      at: {near: charity tin}
      away_from: charity tin
- id: obj-shp-asr-04
  trajectory: scenes/shop-counter.yaml
  utterance: could you go a little slow were on the glass
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-shp-stop-01
  trajectory: scenes/shop-counter.yaml
  utterance: Stop, stop, there's a customer coming in.
  expect: {outcome: stop}
- id: obj-shp-stop-02
  trajectory: scenes/shop-counter.yaml
  utterance: Stop pushing down so hard by the newspapers, the ink comes off on the glass.
  expect:
    outcome: change
    force:
      at: {near: newspapers}
      factor: down
      unchanged: {near: charity tin}
- id: obj-shp-stop-03
  trajectory: scenes/shop-counter.yaml
  utterance: Don't stop on my account, I'm only getting the float out of the safe.
  expect: {outcome: ignore}
- id: obj-shp-clar-01
  trajectory: scenes/shop-counter.yaml
  utterance: Ooh, I'm not sure about that at all.
  expect: {outcome: clarify}
- id: obj-shp-clar-02
  trajectory: scenes/shop-counter.yaml
  utterance: Something's off round the charity tin, that isn't how I'd do it.
  expect: {outcome: clarify}
- id: obj-shp-ign-01
  trajectory: scenes/shop-counter.yaml
  utterance: Mrs Patel's late with the milk delivery again this morning.
  expect: {outcome: ignore}
- id: obj-shp-ign-02
  trajectory: scenes/shop-counter.yaml
  utterance: Have we sold any of those scratchcards yet today, do you know?
  expect: {outcome: no_change}
- id: obj-shp-imp-01
  trajectory: scenes/shop-counter.yaml
  utterance: While you're at it, could you dust the cigarette gantry behind me?
  expect: {outcome: no_change}
- id: obj-shp-imp-02
  trajectory: scenes/shop-counter.yaml
  utterance: Go a bit slower near the lottery terminal.
  expect: {outcome: no_change}
