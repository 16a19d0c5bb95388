# cases/heldout65: held-back set, never tune on it (see README.md)
cases:
- id: obj-ves-vel-01
  trajectory: scenes/vestry-table.yaml
  utterance: Could you get a move on? Evensong starts at six.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-ves-vel-02
  trajectory: scenes/vestry-table.yaml
  utterance: Just slow it down a touch, you're flapping that duster about.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-ves-vel-03
  trajectory: scenes/vestry-table.yaml
  utterance: Take it really slowly round the candlestick, it goes over if you so much as breathe on it.
  expect:
    outcome: change
    velocity:
      at:
        near: brass candlestick
      factor: down
      unchanged:
        near: service register
- id: obj-ves-vel-04
  trajectory: scenes/vestry-table.yaml
  utterance: Honestly, you could do the whole table at double the speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: obj-ves-frc-01
  trajectory: scenes/vestry-table.yaml
  utterance: A wee bit more elbow grease, there's candle wax on it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-ves-frc-02
  trajectory: scenes/vestry-table.yaml
  utterance: Go gently on the plate, it marks if you look at it funny.
  expect:
    outcome: change
    force:
      at:
        near: collection plate
      factor: down
      unchanged:
        near: water jug
- id: obj-ves-frc-03
  trajectory: scenes/vestry-table.yaml
  utterance: Half the pressure, please, that's old oak and the wax polish is still soft.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-ves-pos-01
  trajectory: scenes/vestry-table.yaml
  utterance: Get in nearer the hymn books, the dust collects all round them.
  expect:
    outcome: change
    position:
      at:
        near: hymn books
      toward: hymn books
- id: obj-ves-pos-02
  trajectory: scenes/vestry-table.yaml
  utterance: Give the jug a wide berth, it's full to the brim.
  expect:
    outcome: change
    position:
      at:
        near: water jug
      away_from: water jug
- id: obj-ves-pos-03
  trajectory: scenes/vestry-table.yaml
  utterance: Shift over a little to the left, you're missing a strip along that side.
  expect:
    outcome: change
    position:
      at: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]
      direction: left
- id: obj-ves-pos-04
  trajectory: scenes/vestry-table.yaml
  utterance: Reach further forward, the far edge hasn't had a look in.
  expect:
    outcome: change
    position:
      at: *id001
      direction: forward
- id: obj-ves-pos-05
  trajectory: scenes/vestry-table.yaml
  utterance: Hold it a couple of centimetres higher, you keep catching the lace runner.
  expect:
    outcome: change
    position:
      at: *id001
      direction: up
- id: obj-ves-pos-06
  trajectory: scenes/vestry-table.yaml
  utterance: Not so near the bell, please, if that rings they'll all think the service is starting.
  expect:
    outcome: change
    position:
      at:
        near: hand bell
      away_from: hand bell
- id: obj-ves-stage-01
  trajectory: scenes/vestry-table.yaml
  utterance: Come in a bit slower at the start, you made me jump just now.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: [0.6, 0.95]
      unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]
- id: obj-ves-stage-02
  trajectory: scenes/vestry-table.yaml
  utterance: Once you've done and you're heading back, you can put your foot down.
  expect:
    outcome: change
    velocity:
      at: [27]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]
- id: obj-ves-multi-01
  trajectory: scenes/vestry-table.yaml
  utterance: Slower and gentler all round, everything in here is ancient.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-ves-multi-02
  trajectory: scenes/vestry-table.yaml
  utterance: Lighter on the register, but you can speed up everywhere else.
  expect:
    outcome: change
    force:
      at:
        near: service register
      factor: down
      unchanged:
        near: brass candlestick
    velocity:
      at:
        near: water jug
      factor: up
- id: obj-ves-multi-03
  trajectory: scenes/vestry-table.yaml
  utterance: Closer in to the candlestick and a bit firmer there, the brass base is all tarnished.
  expect:
    outcome: change
    position:
      at:
        near: brass candlestick
      toward: brass candlestick
    force:
      at:
        near: brass candlestick
      factor: up
      unchanged:
        near: service register
- id: obj-ves-hist-01
  trajectory: scenes/vestry-table.yaml
  history:
  - utterance: A bit faster, if you would.
    reply: "global:\n    velocity: 1.3\nI'm going a little faster."
  utterance: Go on, bit more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-ves-hist-02
  trajectory: scenes/vestry-table.yaml
  history:
  - utterance: Gentler near the collection plate.
    reply: "collection plate:\n    force: 1/2.0\nI'll be gentler at the collection plate."
  utterance: Actually, put that back how it was, it needs a proper rub.
  expect:
    outcome: change
    force:
      at:
        near: collection plate
      factor: up
      unchanged:
        near: water jug
- id: obj-ves-hist-03
  trajectory: scenes/vestry-table.yaml
  history:
  - utterance: Hmm, that's not right by the books.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the hymn books?"
  utterance: Too heavy-handed on them. Softer, please.
  expect:
    outcome: change
    force:
      at:
        near: hymn books
      factor: down
      unchanged:
        near: hand bell
- id: obj-ves-hist-04
  trajectory: scenes/vestry-table.yaml
  history:
  - utterance: Not so close to the hand bell.
    reply: "hand bell:\n    attract: 1/2.0\nI'll keep further from the hand bell."
  utterance: No, other way round, I meant get closer to it.
  expect:
    outcome: change
    position:
      at:
        closest: hand bell
        count: 2
      toward: hand bell
- id: obj-ves-asr-01
  trajectory: scenes/vestry-table.yaml
  utterance: go slow a round the candle stick
  expect:
    outcome: change
    velocity:
      at:
        near: brass candlestick
      factor: down
      unchanged:
        near: service register
- id: obj-ves-asr-02
  trajectory: scenes/vestry-table.yaml
  utterance: press hard or on the him books
  expect:
    outcome: change
    force:
      at:
        near: hymn books
      factor: up
      unchanged:
        near: hand bell
- id: obj-ves-asr-03
  trajectory: scenes/vestry-table.yaml
  utterance: keep a way from the water jog
  expect:
    outcome: change
    position:
      at:
        near: water jug
      away_from: water jug
- id: obj-ves-asr-04
  trajectory: scenes/vestry-table.yaml
  utterance: fast or please were late for the service
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-ves-stop-01
  trajectory: scenes/vestry-table.yaml
  utterance: Stop! The bell's rolling off!
  expect:
    outcome: stop
- id: obj-ves-stop-02
  trajectory: scenes/vestry-table.yaml
  utterance: Please stop now, the vicar needs the table.
  expect:
    outcome: stop
- id: obj-ves-stop-03
  trajectory: scenes/vestry-table.yaml
  utterance: Stop scrubbing so hard on the register, that cover's real leather.
  expect:
    outcome: change
    force:
      at:
        near: service register
      factor: down
      unchanged:
        near: brass candlestick
- id: obj-ves-clar-01
  trajectory: scenes/vestry-table.yaml
  utterance: Hmm, no. That's not how I'd do it.
  expect:
    outcome: clarify
- id: obj-ves-clar-02
  trajectory: scenes/vestry-table.yaml
  utterance: Something's not right over by the candlestick.
  expect:
    outcome: clarify
- id: obj-ves-clar-03
  trajectory: scenes/vestry-table.yaml
  utterance: Oh dear. I'm not keen on that at all.
  expect:
    outcome: clarify
- id: obj-ves-ign-01
  trajectory: scenes/vestry-table.yaml
  utterance: The flowers for Sunday still haven't turned up.
  expect:
    outcome: ignore
- id: obj-ves-ign-02
  trajectory: scenes/vestry-table.yaml
  utterance: Mrs Hughes is forever leaving her reading glasses in here.
  expect:
    outcome: ignore
- id: obj-ves-imp-01
  trajectory: scenes/vestry-table.yaml
  utterance: Give the pulpit a good going-over while you're at it.
  expect:
    outcome: no_change
- id: obj-ves-imp-02
  trajectory: scenes/vestry-table.yaml
  utterance: Mind the chalice when you get near it.
  expect:
    outcome: no_change
