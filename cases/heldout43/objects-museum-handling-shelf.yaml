# cases/heldout43: held-back set, never tune on it (see README.md)
cases:
  - id: obj-mus-vel-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Could you take it a little slower? Some of these pieces are older than both of us put together."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-mus-vel-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "You're crawling along, we've still got three more cases to do before the doors open."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-mus-vel-03
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Go about twenty per cent quicker, would you."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: obj-mus-vel-04
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Ease right off on the speed when you're going past the pocket watch."
    expect:
      outcome: change
      velocity: {at: {near: pocket watch}, factor: down, unchanged: [15, 16, 17, 18, 19]}
  - id: obj-mus-frc-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "That brush is barely touching, give it a bit more pressure."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 2.0]}
  - id: obj-mus-frc-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Much lighter touch please, that's gilding on there and it flakes if you so much as look at it."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-mus-frc-03
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Don't press so hard around the coins."
    expect:
      outcome: change
      force: {at: {near: coin tray}, factor: down, unchanged: [3, 4, 5, 14, 15, 16, 17, 18]}
  - id: obj-mus-pos-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "You're going right up against the ship in a bottle, give it a wider berth."
    expect:
      outcome: change
      position: {at: {near: ship in a bottle}, away_from: ship in a bottle}
  - id: obj-mus-pos-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Get in closer to the oil lamp, there's a ring of dust all round its base."
    expect:
      outcome: change
      position: {at: {near: oil lamp}, toward: oil lamp}
  - id: obj-mus-pos-03
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Shift the whole thing over a touch to the left."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23], direction: left}
  - id: obj-mus-pos-04
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Reach a little further forward, you keep missing the strip along the far edge."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23], direction: forward}
  - id: obj-mus-pos-05
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Your brush is riding too high, drop it down a centimetre or so."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23], direction: down}
  - id: obj-mus-pos-06
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Keep well away from the bust, its nose is chipped enough as it is."
    expect:
      outcome: change
      position: {at: {near: bronze bust}, away_from: bronze bust}
  - id: obj-mus-stage-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Come in a bit slower at the start, before you touch down on the shelf."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-mus-stage-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Once you've finished and you're pulling away, you can get a move on."
    expect:
      outcome: change
      velocity: {at: [24, 25], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-mus-multi-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Slower and gentler near those clay pots, they're only held together with glue and hope."
    expect:
      outcome: change
      velocity: {at: {near: clay pots}, factor: down, unchanged: [3, 4, 8, 9, 10, 16, 17]}
      force: {at: {near: clay pots}, factor: down, unchanged: [3, 4, 8, 9, 10, 16, 17]}
  - id: obj-mus-multi-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Speed up a little overall, but keep your distance from the pocket watch."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: pocket watch}, away_from: pocket watch}
  - id: obj-mus-multi-03
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Press a touch firmer, and move over to the right slightly while you're at it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23], direction: right}
  - id: obj-mus-hist-01
    trajectory: scenes/museum-handling-shelf.yaml
    history:
      - utterance: "Slow down, please."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "A shade more, if you would."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: obj-mus-hist-02
    trajectory: scenes/museum-handling-shelf.yaml
    history:
      - utterance: "Slow down near the clay pots."
        reply: "clay pots:\n    velocity: 1/2.0\nI'm slowing down near the clay pots."
    utterance: "No, sorry, I meant the oil lamp, not the pots."
    expect:
      outcome: change
      velocity: {at: {near: oil lamp}, factor: down}
  - id: obj-mus-hist-03
    trajectory: scenes/museum-handling-shelf.yaml
    history:
      - utterance: "Take it easier on the pressure."
        reply: "global:\n    force: 1/2.0\nI'm pressing more lightly."
    utterance: "Oh, scrap that last one, put it back the way you had it."
    expect:
      outcome: change
      force: {at: all, factor: [1.6, 2.5]}
  - id: obj-mus-hist-04
    trajectory: scenes/museum-handling-shelf.yaml
    history:
      - utterance: "Hmm, I'm not happy with how you're doing the coin tray."
        reply: "global:\n    clarification: true\nWhat would you like me to change around the coin tray?"
    utterance: "You're going at it too hard, just be gentler with it."
    expect:
      outcome: change
      force: {at: {near: coin tray}, factor: down}
  - id: obj-mus-asr-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "go slow a near the pocket wash"
    expect:
      outcome: change
      velocity: {at: {near: pocket watch}, factor: down, unchanged: [15, 16, 17, 18, 19]}
  - id: obj-mus-asr-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "keep a way from the shipping a bottle"
    expect:
      outcome: change
      position: {at: {near: ship in a bottle}, away_from: ship in a bottle}
  - id: obj-mus-asr-03
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "jen tler round the coin tree please"
    expect:
      outcome: change
      force: {at: {near: coin tray}, factor: down, unchanged: [3, 4, 5, 14, 15, 16, 17, 18]}
  - id: obj-mus-asr-04
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "could you go a bit fast or now past the all lamp"
    expect:
      outcome: change
      velocity: {at: {near: oil lamp}, factor: up, unchanged: [7, 8, 9, 10, 11, 12, 21, 22, 23]}
  - id: obj-mus-stop-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Stop, stop, there's a child leaning right over the case!"
    expect:
      outcome: stop
  - id: obj-mus-stop-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Please stop now, the fire alarm's going."
    expect:
      outcome: stop
  - id: obj-mus-stop-03
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Stop flicking the brush so fast past the bottle."
    expect:
      outcome: change
      velocity: {at: {near: ship in a bottle}, factor: down, unchanged: [3, 4, 5, 14, 15, 16, 17, 18]}
  - id: obj-mus-clar-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Hmm, no, that's not how we do things in here."
    expect:
      outcome: clarify
  - id: obj-mus-clar-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Something about the way you're going round the bust bothers me."
    expect:
      outcome: clarify
  - id: obj-mus-clar-03
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Oh, I'm not sure I like the look of that."
    expect:
      outcome: clarify
  - id: obj-mus-ign-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "We had nearly two thousand visitors through here on Saturday."
    expect:
      outcome: ignore
  - id: obj-mus-ign-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Morning, Janet! There's fresh coffee in the staff room if you want one."
    expect:
      outcome: ignore
  - id: obj-mus-imp-01
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Go slowly when you're near the dinosaur skull."
    expect:
      outcome: no_change
  - id: obj-mus-imp-02
    trajectory: scenes/museum-handling-shelf.yaml
    utterance: "Give the stuffed owl a wide berth, will you?"
    expect:
      outcome: no_change
