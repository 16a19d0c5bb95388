# cases/heldout22: held-back set, never tune on it (see README.md)
cases:
  - id: obj-hth-vel-slower-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Slow down, you're making me dizzy just watching."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-hth-vel-twice-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Could you go twice as fast? My programme starts at six."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: obj-hth-vel-local-03
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Nice and steady past the potted fern, it's only just perked up again."
    expect:
      outcome: change
      velocity: {at: {near: "potted fern"}, factor: down, unchanged: {near: "log basket"}}
  - id: obj-hth-vel-bit-04
    trajectory: scenes/fireside-hearth.yaml
    utterance: "A smidge quicker, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-hth-frc-more-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Put a bit more welly into it, that soot's baked on."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-hth-frc-much-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Much harder than that, you're barely touching the stone."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: obj-hth-frc-local-03
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Not so much pressure around the candle lantern, the glass in it rattles."
    expect:
      outcome: change
      force: {at: {near: "candle lantern"}, factor: down, unchanged: {near: "log basket"}}
  - id: obj-hth-frc-quarter-04
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Cut the pressure back by about a quarter."
    expect:
      outcome: change
      force: {at: all, factor: [0.7, 0.8]}
  - id: obj-hth-pos-toward-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Get right in close to the log basket, there's bits of bark all round it."
    expect:
      outcome: change
      position: {at: {near: "log basket"}, toward: "log basket"}
  - id: obj-hth-pos-toward-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Work in nearer the poker stand, it's filthy round the base."
    expect:
      outcome: change
      position: {at: {near: "poker stand"}, toward: "poker stand"}
  - id: obj-hth-pos-away-03
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Give the potted fern a wider berth, the fronds snap if you look at them."
    expect:
      outcome: change
      position: {at: {near: "potted fern"}, away_from: "potted fern"}
  - id: obj-hth-pos-left-04
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Shift a little to the left, there's ash all down that side."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30], direction: left}
  - id: obj-hth-pos-forward-05
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Reach a touch further forward, you're missing the strip nearest the fire."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30], direction: forward}
  - id: obj-hth-stage-approach-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "On your way over to the hearth go slower, you nearly clipped my footstool."
    expect:
      outcome: change
      velocity: {at: [1, 2, 3], factor: down, unchanged: [7, 13, 19, 22, 27]}
  - id: obj-hth-stage-retreat-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "When you're done, head back quicker, I'd like my view of the fire back."
    expect:
      outcome: change
      velocity: {at: [31, 32], factor: up, unchanged: [7, 13, 19, 22, 27]}
  - id: obj-hth-multi-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Slower and gentler, please, it's very old stone."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: obj-hth-multi-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Bit more pressure, and keep away from the candle lantern."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: "candle lantern"}, away_from: "candle lantern"}
  - id: obj-hth-multi-03
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Speed up a bit but go softer by the potted fern."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: "potted fern"}, factor: down, unchanged: {near: "log basket"}}
  - id: obj-hth-hist-even-01
    trajectory: scenes/fireside-hearth.yaml
    history:
      - utterance: "Go a little slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Even slower than that, please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-hth-hist-undo-02
    trajectory: scenes/fireside-hearth.yaml
    history:
      - utterance: "Press harder near the log basket."
        reply: "log basket:\n    force: 2.0\nI'm pressing harder near the log basket."
    utterance: "Oops, scrap that, go back to how you were."
    expect:
      outcome: change
      force: {at: {near: "log basket"}, factor: down, unchanged: {near: "potted fern"}}
  - id: obj-hth-hist-more-03
    trajectory: scenes/fireside-hearth.yaml
    history:
      - utterance: "Shift to the right a bit."
        reply: "global:\n    shift:\n        right: 0.03\nI'm moving a little to the right."
    utterance: "Go on, a bit further over still."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30], direction: right}
  - id: obj-hth-hist-meant-04
    trajectory: scenes/fireside-hearth.yaml
    history:
      - utterance: "Go slower by the candle lantern."
        reply: "candle lantern:\n    velocity: 1/2.0\nI'll go slower by the candle lantern."
    utterance: "No, no, the poker stand, I said."
    expect:
      outcome: change
      velocity: {at: {near: "poker stand"}, factor: down, unchanged: {near: "log basket"}}
  - id: obj-hth-hist-clar-05
    trajectory: scenes/fireside-hearth.yaml
    history:
      - utterance: "Hmm, not like that by the log basket."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the log basket?"
    utterance: "Don't go so near it, the wicker snags the cloth."
    expect:
      outcome: change
      position: {at: {near: "log basket"}, away_from: "log basket"}
  - id: obj-hth-asr-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "slow down by the lock basket"
    expect:
      outcome: change
      velocity: {at: {near: "log basket"}, factor: down, unchanged: {near: "potted fern"}}
  - id: obj-hth-asr-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "could you be a bit jen teller on the hearth"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-hth-asr-03
    trajectory: scenes/fireside-hearth.yaml
    utterance: "a bit fast her please"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-hth-asr-04
    trajectory: scenes/fireside-hearth.yaml
    utterance: "wipe closer to the can dull lantern"
    expect:
      outcome: change
      position: {at: {near: "candle lantern"}, toward: "candle lantern"}
  - id: obj-hth-stop-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Stop, the dog's just wandered in."
    expect:
      outcome: stop
  - id: obj-hth-stop-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Oh heavens, stop now!"
    expect:
      outcome: stop
  - id: obj-hth-stop-not-03
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Stop banging into the poker stand, it'll topple over."
    expect:
      outcome: change
      position: {at: {near: "poker stand"}, away_from: "poker stand"}
  - id: obj-hth-stop-not-04
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Stop going so slowly, we'll be here all night."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-hth-clar-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "That doesn't look right to me, dear."
    expect:
      outcome: clarify
  - id: obj-hth-clar-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "I'm not happy with what you're doing round the candle lantern."
    expect:
      outcome: clarify
  - id: obj-hth-ign-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "We used to toast crumpets on this fire when I was a girl."
    expect:
      outcome: ignore
  - id: obj-hth-imp-01
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Go slower round the coal bucket."
    expect:
      outcome: no_change
  - id: obj-hth-imp-02
    trajectory: scenes/fireside-hearth.yaml
    utterance: "Could you light the fire when you're done?"
    expect:
      outcome: no_change
