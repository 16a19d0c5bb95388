# cases/heldout14: held-back set, never tune on it (see README.md)
cases:
  - id: obj-mwv-vel-01
    trajectory: scenes/microwave-front.yaml
    utterance: "You're going super slow, speed it up a little."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-mwv-vel-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Slower over the clock, please, I don't want you setting the timer by accident."
    expect:
      outcome: change
      velocity: {at: {near: clock display}, factor: down, unchanged: [13, 14, 15, 16, 17]}
  - id: obj-mwv-vel-03
    trajectory: scenes/microwave-front.yaml
    utterance: "Go much faster, it's only a quick once-over."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: obj-mwv-vel-04
    trajectory: scenes/microwave-front.yaml
    utterance: "Cut your speed right down when you go past the handle."
    expect:
      outcome: change
      velocity: {at: {near: door handle}, factor: down, unchanged: [3, 4, 13, 14, 15, 16]}
  - id: obj-mwv-vel-05
    trajectory: scenes/microwave-front.yaml
    utterance: "Can you go about twenty percent slower on this?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.75, 0.85]}
  - id: obj-mwv-frc-01
    trajectory: scenes/microwave-front.yaml
    utterance: "There's splattered soup all over the glass, give it some welly."
    expect:
      outcome: change
      force: {at: {near: door window}, factor: up, unchanged: [7, 8, 9, 19, 20]}
  - id: obj-mwv-frc-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Don't press so hard on the display, it's only a cheap screen."
    expect:
      outcome: change
      force: {at: {near: clock display}, factor: down, unchanged: [13, 14, 15, 16, 17]}
  - id: obj-mwv-frc-03
    trajectory: scenes/microwave-front.yaml
    utterance: "A tiny bit firmer overall."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-mwv-frc-04
    trajectory: scenes/microwave-front.yaml
    utterance: "Press three times as hard on that sticker, it's really stuck on."
    expect:
      outcome: change
      force: {at: {near: energy sticker}, factor: up, unchanged: [5, 6, 7, 8, 9, 19, 20]}
  - id: obj-mwv-pos-01
    trajectory: scenes/microwave-front.yaml
    utterance: "Get closer in to the handle, that's where the greasy fingerprints are."
    expect:
      outcome: change
      position: {at: {near: door handle}, toward: door handle}
  - id: obj-mwv-pos-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Stay away from the start button, I don't want it switching on."
    expect:
      outcome: change
      position: {at: {near: start button}, away_from: start button}
  - id: obj-mwv-pos-03
    trajectory: scenes/microwave-front.yaml
    utterance: "Go a bit nearer the vents, there's dust caught in them."
    expect:
      outcome: change
      position: {at: {near: air vents}, toward: air vents}
  - id: obj-mwv-pos-04
    trajectory: scenes/microwave-front.yaml
    utterance: "Don't go so near the little clock screen."
    expect:
      outcome: change
      position: {at: {near: clock display}, away_from: clock display}
  - id: obj-mwv-pos-05
    trajectory: scenes/microwave-front.yaml
    utterance: "Move in closer to that energy label, it's all sticky round the edges."
    expect:
      outcome: change
      position: {at: {near: energy sticker}, toward: energy sticker}
  - id: obj-mwv-shift-01
    trajectory: scenes/microwave-front.yaml
    utterance: "A little higher, you're missing the top edge."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], direction: up}
  - id: obj-mwv-shift-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Lower down a touch, there's drips all along the bottom."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], direction: down}
  - id: obj-mwv-shift-03
    trajectory: scenes/microwave-front.yaml
    utterance: "Budge over to the left a bit, would you."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], direction: left}
  - id: obj-mwv-shift-04
    trajectory: scenes/microwave-front.yaml
    utterance: "Shift the whole thing a couple of centimetres to the right."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19], direction: right}
  - id: obj-mwv-stage-01
    trajectory: scenes/microwave-front.yaml
    utterance: "When you pull away afterwards, go a bit quicker."
    expect:
      outcome: change
      velocity: {at: [22], factor: [1.05, 1.6], unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]}
  - id: obj-mwv-stage-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Come in slower to begin with, I'm stood right here."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]}
  - id: obj-mwv-stage-03
    trajectory: scenes/microwave-front.yaml
    utterance: "The bit where you back off at the end is painfully slow."
    expect:
      outcome: change
      velocity: {at: [22], factor: up, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]}
  - id: obj-mwv-multi-01
    trajectory: scenes/microwave-front.yaml
    utterance: "Slower and a bit gentler, it's a brand new microwave."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-mwv-multi-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Press harder on the glass but keep off the clock."
    expect:
      outcome: change
      force: {at: {near: door window}, factor: up, unchanged: [7, 8, 9, 19, 20]}
      position: {at: {near: clock display}, away_from: clock display}
  - id: obj-mwv-multi-03
    trajectory: scenes/microwave-front.yaml
    utterance: "Speed up and stick nearer the handle."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: door handle}, toward: door handle}
  - id: obj-mwv-multi-04
    trajectory: scenes/microwave-front.yaml
    utterance: "Twice as fast and half the pressure, please."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
      force: {at: all, factor: [0.45, 0.55]}
  - id: obj-mwv-hist-01
    trajectory: scenes/microwave-front.yaml
    history:
      - utterance: "Go a bit gentler."
        reply: "global:\n    force: 1/1.5\nI'm being a bit gentler."
    utterance: "Gentler still, it's still a bit much."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-mwv-hist-02
    trajectory: scenes/microwave-front.yaml
    history:
      - utterance: "Move closer to the handle."
        reply: "door handle:\n    attract: 2.0\nI'm moving closer to the door handle."
    utterance: "Undo that, please, it was better before."
    expect:
      outcome: change
      position: {at: {closest: door handle, count: 2}, away_from: door handle}
  - id: obj-mwv-hist-03
    trajectory: scenes/microwave-front.yaml
    history:
      - utterance: "Slow down near the start button."
        reply: "start button:\n    velocity: 1/2.0\nI'll slow down near the start button."
    utterance: "No, I meant the clock, not the start button."
    expect:
      outcome: change
      velocity: {at: {near: clock display}, factor: down, unchanged: [13, 14, 15, 16]}
  - id: obj-mwv-hist-04
    trajectory: scenes/microwave-front.yaml
    history:
      - utterance: "That doesn't look right to me."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're missing the bits up by the vents."
    expect:
      outcome: change
      position: {at: {near: air vents}, toward: air vents}
  - id: obj-mwv-hist-05
    trajectory: scenes/microwave-front.yaml
    history:
      - utterance: "Speed up."
        reply: "global:\n    velocity: 2.0\nI'm speeding up."
    utterance: "Just a smidge more of that, then."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-mwv-asr-01
    trajectory: scenes/microwave-front.yaml
    utterance: "slow down near the clock this play"
    expect:
      outcome: change
      velocity: {at: {near: clock display}, factor: down, unchanged: [13, 14, 15, 16, 17]}
  - id: obj-mwv-asr-02
    trajectory: scenes/microwave-front.yaml
    utterance: "press a bit hard around the handel"
    expect:
      outcome: change
      force: {at: {near: door handle}, factor: up, unchanged: [3, 4, 13, 14, 15, 16]}
  - id: obj-mwv-asr-03
    trajectory: scenes/microwave-front.yaml
    utterance: "stay away from the star button"
    expect:
      outcome: change
      position: {at: {near: start button}, away_from: start button}
  - id: obj-mwv-stop-01
    trajectory: scenes/microwave-front.yaml
    utterance: "Stop! The door's come open."
    expect:
      outcome: stop
  - id: obj-mwv-stop-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Please stop, that's plenty clean."
    expect:
      outcome: stop
  - id: obj-mwv-stop-03
    trajectory: scenes/microwave-front.yaml
    utterance: "Stop rubbing so hard on the sticker, I want to keep it."
    expect:
      outcome: change
      force: {at: {near: energy sticker}, factor: down, unchanged: [5, 6, 7, 8, 9, 19, 20]}
  - id: obj-mwv-stop-04
    trajectory: scenes/microwave-front.yaml
    utterance: "Don't stop, you're nearly done."
    expect:
      outcome: no_change
  - id: obj-mwv-clar-01
    trajectory: scenes/microwave-front.yaml
    utterance: "Nah, that's not what I wanted."
    expect:
      outcome: clarify
  - id: obj-mwv-clar-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Something's off with how you're doing the handle."
    expect:
      outcome: clarify
  - id: obj-mwv-ign-01
    trajectory: scenes/microwave-front.yaml
    utterance: "I only bought this microwave last month, you know."
    expect:
      outcome: ignore
  - id: obj-mwv-ign-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Have you seen where I put my reading glasses?"
    expect:
      outcome: no_change
  - id: obj-mwv-imp-01
    trajectory: scenes/microwave-front.yaml
    utterance: "Can you wipe inside it as well, on the turntable?"
    expect:
      outcome: no_change
  - id: obj-mwv-imp-02
    trajectory: scenes/microwave-front.yaml
    utterance: "Heat my soup up for two minutes when you're done."
    expect:
      outcome: no_change
