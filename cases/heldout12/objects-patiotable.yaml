# cases/heldout12: held-back set, never tune on it (see README.md)
# Object scene: patiotable (scenes/patiotable.yaml), writer C.
cases:
  - id: obj-pat-vel-01
    trajectory: scenes/patiotable.yaml
    utterance: "Ooh, steady on, you're going like the clappers. Slow down."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-pat-vel-02
    trajectory: scenes/patiotable.yaml
    utterance: "Could it go just a tiny bit quicker, love?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-pat-vel-03
    trajectory: scenes/patiotable.yaml
    utterance: "Nice and slow past the candle, it's still lit."
    expect:
      outcome: change
      velocity: {at: {near: citronella candle}, factor: down, unchanged: {near: lemonade jug}}
  - id: obj-pat-vel-04
    trajectory: scenes/patiotable.yaml
    utterance: "You can speed up round the ashtray, no need to dawdle there."
    expect:
      outcome: change
      velocity: {at: {near: ashtray}, factor: up, unchanged: {near: citronella candle}}
  - id: obj-pat-vel-05
    trajectory: scenes/patiotable.yaml
    utterance: "Twice as quick, please, the rain's coming in."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: obj-pat-frc-01
    trajectory: scenes/patiotable.yaml
    utterance: "Put a bit more elbow grease into it, the birds have been at it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-pat-frc-02
    trajectory: scenes/patiotable.yaml
    utterance: "Not so hard, you'll scratch the glass top."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-pat-frc-03
    trajectory: scenes/patiotable.yaml
    utterance: "Softer near the plant pot, I don't want soil everywhere."
    expect:
      outcome: change
      force: {at: {near: flower pot}, factor: down, unchanged: {near: lemonade jug}}
  - id: obj-pat-frc-04
    trajectory: scenes/patiotable.yaml
    utterance: "Really bear down round the lemonade jug, it's left a sticky ring."
    expect:
      outcome: change
      force: {at: {near: lemonade jug}, factor: up, unchanged: {near: flower pot}}
  - id: obj-pat-pos-01
    trajectory: scenes/patiotable.yaml
    utterance: "Mind the brolly pole, you're far too close to it."
    expect:
      outcome: change
      position: {at: {near: parasol pole}, away_from: parasol pole}
  - id: obj-pat-pos-02
    trajectory: scenes/patiotable.yaml
    utterance: "Get nearer the pot, there's soil just round the bottom of it."
    expect:
      outcome: change
      position: {at: {near: flower pot}, toward: flower pot}
  - id: obj-pat-pos-03
    trajectory: scenes/patiotable.yaml
    utterance: "Don't go anywhere near that candle, it's hot."
    expect:
      outcome: change
      position: {at: {near: citronella candle}, away_from: citronella candle}
  - id: obj-pat-pos-05
    trajectory: scenes/patiotable.yaml
    utterance: "You can hug the umbrella a bit more, it's dirty right by it."
    expect:
      outcome: change
      position: {at: {near: parasol pole}, toward: parasol pole}
  - id: obj-pat-dir-01
    trajectory: scenes/patiotable.yaml
    utterance: "Move over to the left a smidge, you've missed a bit."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-pat-dir-02
    trajectory: scenes/patiotable.yaml
    utterance: "Further forward, dear, over towards the far side."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-pat-dir-03
    trajectory: scenes/patiotable.yaml
    utterance: "Shuffle it along to the right a bit."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-pat-stage-01
    trajectory: scenes/patiotable.yaml
    utterance: "Come over slower at the start, you made me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-pat-stage-02
    trajectory: scenes/patiotable.yaml
    utterance: "When you've finished wiping, off you go a bit quicker."
    expect:
      outcome: change
      velocity: {at: [23, 24], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-pat-stage-03
    trajectory: scenes/patiotable.yaml
    utterance: "Heading back to your spot afterwards, take it easy, there's no hurry."
    expect:
      outcome: change
      velocity: {at: [23, 24], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-pat-multi-01
    trajectory: scenes/patiotable.yaml
    utterance: "Slow down and don't press so hard."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: obj-pat-multi-02
    trajectory: scenes/patiotable.yaml
    utterance: "Go a little bit quicker, and keep away from the candle."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: citronella candle}, away_from: citronella candle}
  - id: obj-pat-multi-03
    trajectory: scenes/patiotable.yaml
    utterance: "Slow down near the candle and press harder by the jug."
    expect:
      outcome: change
      velocity: {at: {near: citronella candle}, factor: down, unchanged: {near: lemonade jug}}
      force: {at: {near: lemonade jug}, factor: up, unchanged: {near: citronella candle}}
  - id: obj-pat-multi-04
    trajectory: scenes/patiotable.yaml
    utterance: "Quicker overall, and go more to the right."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: all, direction: right}
  - id: obj-pat-multi-05
    trajectory: scenes/patiotable.yaml
    utterance: "Lighter touch, a lot slower, and not so close to the pole."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
      force: {at: all, factor: down}
      position: {at: {near: parasol pole}, away_from: parasol pole}
  - id: obj-pat-hist-01
    trajectory: scenes/patiotable.yaml
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "A bit slower still."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-pat-hist-02
    trajectory: scenes/patiotable.yaml
    history:
      - utterance: "Move closer to the flower pot."
        reply: "flower pot:\n    attract: 2.0\nI'll move closer to the flower pot."
    utterance: "No, I meant the candle."
    expect:
      outcome: change
      position: {at: {near: citronella candle}, toward: citronella candle}
  - id: obj-pat-hist-03
    trajectory: scenes/patiotable.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Ooh, too much, back off a bit."
    expect:
      outcome: change
      force: {at: all, factor: [0.55, 0.95]}
  - id: obj-pat-hist-04
    trajectory: scenes/patiotable.yaml
    history:
      - utterance: "Hmm."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Press lighter round the pole."
    expect:
      outcome: change
      force: {at: {near: parasol pole}, factor: down, unchanged: {near: ashtray}}
  - id: obj-pat-hist-05
    trajectory: scenes/patiotable.yaml
    history:
      - utterance: "Shift to the right a bit."
        reply: "global:\n    shift:\n        right: 0.03\nI'm moving a bit to the right."
    utterance: "Oops, no, undo that one."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-pat-hist-06
    trajectory: scenes/patiotable.yaml
    history:
      - utterance: "Keep away from the ashtray."
        reply: "ashtray:\n    attract: 1/2.0\nI'll keep away from the ashtray."
    utterance: "Further still, please."
    expect:
      outcome: change
      position: {at: {closest: ashtray, count: 3}, away_from: ashtray}
  - id: obj-pat-asr-01
    trajectory: scenes/patiotable.yaml
    utterance: "slow down by the flour pot"
    expect:
      outcome: change
      velocity: {at: {near: flower pot}, factor: down, unchanged: {near: lemonade jug}}
  - id: obj-pat-asr-02
    trajectory: scenes/patiotable.yaml
    utterance: "be more jen tell on the table"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-pat-asr-03
    trajectory: scenes/patiotable.yaml
    utterance: "stay away from the lemon aid jug"
    expect:
      outcome: change
      position: {at: {near: lemonade jug}, away_from: lemonade jug}
  - id: obj-pat-asr-04
    trajectory: scenes/patiotable.yaml
    utterance: "go faster round the citron Ella candle"
    expect:
      outcome: change
      velocity: {at: {near: citronella candle}, factor: up, unchanged: {near: ashtray}}
  - id: obj-pat-stop-01
    trajectory: scenes/patiotable.yaml
    utterance: "Oh! Stop, the cat's jumped up on the table!"
    expect:
      outcome: stop
  - id: obj-pat-stop-02
    trajectory: scenes/patiotable.yaml
    utterance: "Stop please, my daughter's just at the door."
    expect:
      outcome: stop
  - id: obj-pat-nostop-01
    trajectory: scenes/patiotable.yaml
    utterance: "Stop dithering by the jug and get on with it."
    expect:
      outcome: change
      velocity: {at: {near: lemonade jug}, factor: up}
  - id: obj-pat-nostop-02
    trajectory: scenes/patiotable.yaml
    utterance: "You can stop pressing quite so hard now."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-pat-clar-01
    trajectory: scenes/patiotable.yaml
    utterance: "Oh, I'm not so sure about that."
    expect:
      outcome: clarify
  - id: obj-pat-clar-02
    trajectory: scenes/patiotable.yaml
    utterance: "That doesn't look right round the jug."
    expect:
      outcome: clarify
  - id: obj-pat-ign-01
    trajectory: scenes/patiotable.yaml
    utterance: "The roses are coming on lovely this year."
    expect:
      outcome: ignore
  - id: obj-pat-ign-02
    trajectory: scenes/patiotable.yaml
    utterance: "Is that the postman I can hear?"
    expect:
      outcome: ignore
  - id: obj-pat-imp-01
    trajectory: scenes/patiotable.yaml
    utterance: "Careful near the bird bath, it's a bit wobbly."
    expect:
      outcome: no_change
  - id: obj-pat-imp-02
    trajectory: scenes/patiotable.yaml
    utterance: "Can you move the cushions off the chairs first?"
    expect:
      outcome: no_change
