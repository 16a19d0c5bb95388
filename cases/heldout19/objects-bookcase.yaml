# cases/heldout19: held-back set, never tune on it (see README.md)
cases:
- id: obj-bkc-vel-whizz-01
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Steady on, you're whizzing along that shelf like the house is on fire.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-bkc-vel-pace-02
  trajectory: scenes/bookcase-dusting.yaml
  utterance: You can pick up the pace a bit, it's only a bit of dusting.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-bkc-vel-half-03
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Could you drop to half the speed you're doing now, please?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-bkc-vel-dog-04
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Slow right down when you go past the china dog, it was my mother's.
  expect:
    outcome: change
    velocity:
      at: {near: china dog}
      factor: down
      unchanged: {near: wedding photo}
- id: obj-bkc-frc-sanding-05
  trajectory: scenes/bookcase-dusting.yaml
  utterance: You're going at that shelf like you're sanding it, ease off.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-bkc-frc-grease-06
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Put a bit more elbow grease into it, the dust's not shifting.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-bkc-frc-photo-07
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Go really gently round the wedding photo, the glass is loose in the frame.
  expect:
    outcome: change
    force:
      at: {near: wedding photo}
      factor: down
      unchanged: {near: carriage clock}
- id: obj-bkc-pos-clock-08
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Get right in close to the carriage clock, there's a ring of dust round its feet.
  expect:
    outcome: change
    position:
      at: {near: carriage clock}
      toward: carriage clock
- id: obj-bkc-pos-books-09
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Can you go nearer the paperbacks? You're missing all the fluff next to them.
  expect:
    outcome: change
    position:
      at: {near: pile of paperbacks}
      toward: pile of paperbacks
- id: obj-bkc-pos-candle-10
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Keep well clear of that candlestick, it topples over if you so much as breathe on it.
  expect:
    outcome: change
    position:
      at: {near: brass candlestick}
      away_from: brass candlestick
- id: obj-bkc-pos-dog-11
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Don't go so close to the china dog, you'll have its ears off.
  expect:
    outcome: change
    position:
      at: {near: china dog}
      away_from: china dog
- id: obj-bkc-dir-left-12
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Shift over to the left a touch, you're not quite getting to the end.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-bkc-dir-backline-13
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Reach in a little further towards the back of the shelf, there's a line of dust along the wall.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-bkc-stage-in-14
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Take your time coming over to the bookcase, there's no rush.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
- id: obj-bkc-stage-out-15
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Once you've done the shelf you can zip back to where you started.
  expect:
    outcome: change
    velocity:
      at: [17, 18]
      factor: up
      unchanged: *id001
- id: obj-bkc-multi-slowlight-16
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Slower and lighter, please, these ornaments are precious to me.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-bkc-multi-fastphoto-17
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Go faster on the whole, but be gentle round the wedding photo.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: wedding photo}
      factor: down
      unchanged: {near: carriage clock}
- id: obj-bkc-multi-candlepress-18
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Stay away from the candlestick and give it a bit more pressure overall.
  expect:
    outcome: change
    position:
      at: {near: brass candlestick}
      away_from: brass candlestick
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-bkc-hist-slower-19
  trajectory: scenes/bookcase-dusting.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm going a little slower."
  utterance: Still too quick for my liking, slower again.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-bkc-hist-undo-20
  trajectory: scenes/bookcase-dusting.yaml
  history:
  - utterance: Press harder on the shelf.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Oh no, that's too much, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-bkc-hist-meant-21
  trajectory: scenes/bookcase-dusting.yaml
  history:
  - utterance: Come closer to the carriage clock.
    reply: "carriage clock:\n    attract: 2.0\nI'm moving closer to the carriage clock."
  utterance: Sorry, I meant the china dog, not the clock.
  expect:
    outcome: change
    position:
      at: {near: china dog}
      toward: china dog
- id: obj-bkc-hist-answer-22
  trajectory: scenes/bookcase-dusting.yaml
  history:
  - utterance: That's not right at all.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're banging about on the shelf, it's too heavy-handed.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-bkc-asr-clock-23
  trajectory: scenes/bookcase-dusting.yaml
  utterance: be more jen tell near the marriage clock
  expect:
    outcome: change
    force:
      at: {near: carriage clock}
      factor: down
      unchanged: {near: wedding photo}
- id: obj-bkc-asr-books-24
  trajectory: scenes/bookcase-dusting.yaml
  utterance: come closer to the pile of paper bags
  expect:
    outcome: change
    position:
      at: {near: pile of paperbacks}
      toward: pile of paperbacks
- id: obj-bkc-asr-slow-25
  trajectory: scenes/bookcase-dusting.yaml
  utterance: slow or please your going to fast
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-bkc-asr-right-26
  trajectory: scenes/bookcase-dusting.yaml
  utterance: can you shift a bit more to the write
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-bkc-stop-clock-27
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Stop, stop, the clock's going over!
  expect: {outcome: stop}
- id: obj-bkc-stop-enough-28
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Please stop now, that's plenty for one day.
  expect: {outcome: stop}
- id: obj-bkc-stop-creeping-29
  trajectory: scenes/bookcase-dusting.yaml
  utterance: You can stop creeping past the china dog, it won't bite.
  expect:
    outcome: change
    velocity:
      at: {near: china dog}
      factor: up
      unchanged: {near: wedding photo}
- id: obj-bkc-stop-notyet-30
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Don't stop yet, mind, there's still the back of the shelf to do.
  expect: {outcome: no_change}
- id: obj-bkc-clar-nothow-31
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Hmm. No. That's not how I'd have gone about it.
  expect: {outcome: clarify}
- id: obj-bkc-clar-photo-32
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Something's not quite right around the wedding photo.
  expect: {outcome: clarify}
- id: obj-bkc-ign-present-33
  trajectory: scenes/bookcase-dusting.yaml
  utterance: That clock was my retirement present from the railway, you know.
  expect: {outcome: ignore}
- id: obj-bkc-ign-dust-34
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Goodness, look at the dust on these books, when did I last do this?
  expect: {outcome: ignore}
- id: obj-bkc-imp-telly-35
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Could you give the top of the telly a dust while you're at it?
  expect: {outcome: no_change}
- id: obj-bkc-imp-polish-36
  trajectory: scenes/bookcase-dusting.yaml
  utterance: Put some polish on it so the room smells nice.
  expect: {outcome: no_change}
