# cases/heldout18: held-back set, never tune on it (see README.md)
cases:
- id: obj-mtl-vel-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: You're going at a snail's pace there, love, can you get a move on?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-mtl-vel-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Just a touch slower, it makes me nervous when you zip along like that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-mtl-vel-03
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Take it really slowly when you go past the carriage clock, it was my father's.
  expect:
    outcome: change
    velocity:
      at: {near: carriage clock}
      factor: down
      unchanged: {near: birthday cards}
- id: obj-mtl-vel-04
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Could you do it about twice as quick as you are now?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.85, 2.15]
- id: obj-mtl-frc-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: You're pressing down far too hard, you'll scratch the wood.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.3, 0.6]
- id: obj-mtl-frc-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Put a bit more elbow grease into it, there's a lot of dust up there.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-mtl-frc-03
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Go gently round the china dog, its ear is already chipped.
  expect:
    outcome: change
    force:
      at: {near: china dog}
      factor: down
      unchanged: {near: brass candlestick}
- id: obj-mtl-frc-04
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: There's a sticky ring on the wood by the birthday cards, press a bit harder there.
  expect:
    outcome: change
    force:
      at: {near: birthday cards}
      factor: up
      unchanged: {near: carriage clock}
- id: obj-mtl-pos-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Get in a bit closer to the candlestick, you're missing the dust round its base.
  expect:
    outcome: change
    position:
      at: {near: brass candlestick}
      toward: brass candlestick
- id: obj-mtl-pos-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Keep well clear of the wedding photo, I don't want it knocked over.
  expect:
    outcome: change
    position:
      at: {near: wedding photo}
      away_from: wedding photo
- id: obj-mtl-pos-03
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: You're a bit far over, shift it left a little.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-mtl-pos-04
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Bring it a little more towards me, you're missing the front lip of the shelf.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-mtl-pos-05
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Reach further in towards the wall, you're only doing the front.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-mtl-stage-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: When you're coming over to start, come in slower, you made me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
- id: obj-mtl-stage-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: On your way back out you can speed up, no need to dawdle once the shelf's done.
  expect:
    outcome: change
    velocity:
      at: [20, 21]
      factor: up
      unchanged: *id001
- id: obj-mtl-multi-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Slower and softer round the wedding photo, please.
  expect:
    outcome: change
    velocity:
      at: {near: wedding photo}
      factor: down
      unchanged: {near: brass candlestick}
    force:
      at: {near: wedding photo}
      factor: down
      unchanged: {near: birthday cards}
- id: obj-mtl-multi-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Speed up generally, but stay away from the china dog.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: china dog}
      away_from: china dog
- id: obj-mtl-multi-03
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Press a little harder and shift a bit to the right.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
    position: {at: all, direction: right}
- id: obj-mtl-hist-01
  trajectory: scenes/mantelpiece-dusting.yaml
  history:
  - {utterance: 'Go slower, would you.', reply: "global:\n    velocity: 1/2.0\nI'm slowing down."}
  utterance: Ooh, a smidge more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: obj-mtl-hist-02
  trajectory: scenes/mantelpiece-dusting.yaml
  history:
  - {utterance: Keep away from the brass candlestick., reply: "brass candlestick:\n    attract: 1/2.0\n\
      I'll keep away from the candlestick."}
  utterance: Actually no, put that back how it was.
  expect:
    outcome: change
    position:
      at: {closest: brass candlestick, count: 2}
      toward: brass candlestick
- id: obj-mtl-hist-03
  trajectory: scenes/mantelpiece-dusting.yaml
  history:
  - {utterance: Move over to the left a bit., reply: "global:\n    shift:\n        left: 0.02\nI'm moving\
      \ a bit to the left."}
  utterance: Not that way, the opposite way.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-mtl-hist-04
  trajectory: scenes/mantelpiece-dusting.yaml
  history:
  - {utterance: Something's not right., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change?"}
  utterance: You're catching the edge of the birthday cards, keep off them.
  expect:
    outcome: change
    position:
      at: {near: birthday cards}
      away_from: birthday cards
- id: obj-mtl-hist-05
  trajectory: scenes/mantelpiece-dusting.yaml
  history:
  - {utterance: Be gentler near the brass candlestick., reply: "brass candlestick:\n    force: 1/2.0\n\
      I'll be gentler near the candlestick."}
  utterance: Sorry, I meant the clock, not the candlestick.
  expect:
    outcome: change
    force:
      at: {near: carriage clock}
      factor: down
- id: obj-mtl-asr-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: slow down near the marriage clock please
  expect:
    outcome: change
    velocity:
      at: {near: carriage clock}
      factor: down
      unchanged: {near: china dog}
- id: obj-mtl-asr-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: keep away from the welding photo
  expect:
    outcome: change
    position:
      at: {near: wedding photo}
      away_from: wedding photo
- id: obj-mtl-asr-03
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: come closer to the glass candle stick
  expect:
    outcome: change
    position:
      at: {near: brass candlestick}
      toward: brass candlestick
- id: obj-mtl-asr-04
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: press a bit sofa
  expect:
    outcome: change
    force:
      at: all
      factor: [0.5, 0.95]
- id: obj-mtl-stop-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Stop, stop, the photo's wobbling!
  expect: {outcome: stop}
- id: obj-mtl-stop-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Right, that's plenty for today, please stop now.
  expect: {outcome: stop}
- id: obj-mtl-stop-03
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Stop flicking the duster about so fast, you're spreading the dust everywhere.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-mtl-stop-04
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Don't stop, you're doing grand, just go easier on the pressure.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-mtl-clar-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Hmm, no, that's not how I'd do it.
  expect: {outcome: clarify}
- id: obj-mtl-clar-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Something about the way you're doing the clock bothers me.
  expect: {outcome: clarify}
- id: obj-mtl-ign-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: That clock's been in the family since nineteen fifty two.
  expect: {outcome: ignore}
- id: obj-mtl-imp-01
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: While you're at it, give the picture above the fireplace a wipe.
  expect: {outcome: no_change}
- id: obj-mtl-imp-02
  trajectory: scenes/mantelpiece-dusting.yaml
  utterance: Take extra care around the vase, won't you.
  expect: {outcome: no_change}
