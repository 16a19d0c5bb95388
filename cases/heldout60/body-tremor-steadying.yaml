# cases/heldout60: held-back set, never tune on it (see README.md)
cases:
  - id: vel-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Slower, please, I can't keep up with you."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Could you move along my arm a touch quicker?"
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: [1.03, 1.9]}
  - id: vel-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Three times as fast would be fine, honestly."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.4, 3.05]}
  - id: vel-trem-04
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Take more time at my wrist, don't rush it."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: vel-trem-05
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Round the elbow you can go a little bit faster."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: [1.03, 1.7], unchanged: {near: left wrist}}
  - id: frc-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Lean on a bit more, it helps with the shaking."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "That's far too heavy, I can hardly lift my fingers."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.6]}
  - id: frc-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Less weight on the back of my hand, please."
    expect:
      outcome: change
      force: {at: {near: left hand}, factor: down, unchanged: {near: left elbow}}
  - id: frc-trem-04
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Could you hold the elbow end a bit firmer?"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [1.03, 1.7], unchanged: {near: left hand}}
  - id: frc-trem-05
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Can you halve the pressure for me?"
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "You're too far down on my hand, shift further up my arm."
    expect:
      outcome: change
      position: {at: {near: left hand}, toward: left wrist}
  - id: pos-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Not so close to my wrist bone, please."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Could you sit a little nearer the elbow when you're up there?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-trem-04
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Move down towards my hand a bit when you're at the wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left hand}
  - id: pos-trem-05
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Keep off my knuckles, they're arthritic."
    expect:
      outcome: change
      position: {at: {near: left hand}, away_from: left hand}
  - id: pos-trem-06
    trajectory: scenes/tremor-steadying.yaml
    utterance: "When you're on my wrist, come up my arm a bit more."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stage-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Come in a bit slower at the start, you make me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16]}
  - id: stage-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "You can pull away faster once you're done."
    expect:
      outcome: change
      velocity: {at: [17, 18], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16]}
  - id: stage-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "On your way in, you needn't be so slow."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16]}
  - id: multi-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Slower and heavier, that's what settles the tremor."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: up}
  - id: multi-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Lighter on my hand but a bit quicker overall."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left hand}, factor: down, unchanged: {near: left elbow}}
  - id: multi-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Press harder at the elbow and don't get so close to my wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left hand}}
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: hist-trem-01
    trajectory: scenes/tremor-steadying.yaml
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Lovely, a smidge more."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-trem-02
    trajectory: scenes/tremor-steadying.yaml
    history:
      - utterance: "Go slower on my wrist."
        reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down at your wrist."
    utterance: "Actually, forget I said that about the wrist."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: up, unchanged: {near: left elbow}}
  - id: hist-trem-03
    trajectory: scenes/tremor-steadying.yaml
    history:
      - utterance: "That's a bit off."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're pressing a bit too hard."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: hist-trem-04
    trajectory: scenes/tremor-steadying.yaml
    history:
      - utterance: "Move closer to my wrist."
        reply: "left wrist:\n    attract: 2.0\nI'm moving closer to your wrist."
    utterance: "No, I meant my elbow."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: hist-trem-05
    trajectory: scenes/tremor-steadying.yaml
    history:
      - utterance: "Speed up a little."
        reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
    utterance: "Too much, bring it down a notch."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: asr-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "lighter on my risk please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "your pressing to hard on the back of my and"
    expect:
      outcome: change
      force: {at: {near: left hand}, factor: down, unchanged: {near: left elbow}}
  - id: asr-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "can you go a little quick her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-trem-04
    trajectory: scenes/tremor-steadying.yaml
    utterance: "move up to words my elbow from the wrist"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-trem-05
    trajectory: scenes/tremor-steadying.yaml
    utterance: "be jen tool at the elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left hand}}
  - id: stop-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Stop! My hand's cramping."
    expect:
      outcome: stop
  - id: stop-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Right, I've had enough of that for now, stop please."
    expect:
      outcome: stop
  - id: stop-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Oh stop, stop, I've knocked my tea over."
    expect:
      outcome: stop
  - id: stop-trem-04
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Don't stop, it's actually helping."
    expect:
      outcome: ignore
  - id: clar-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "I don't know, something's not right."
    expect:
      outcome: clarify
  - id: clar-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Ooh, my wrist isn't happy with that."
    expect:
      outcome: clarify
  - id: clar-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Eh, could you do it differently?"
    expect:
      outcome: clarify
  - id: ign-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "The doctor says the new tablets should help with the shaking."
    expect:
      outcome: ignore
  - id: ign-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "I used to be a watchmaker, if you can believe it."
    expect:
      outcome: ignore
  - id: ign-trem-03
    trajectory: scenes/tremor-steadying.yaml
    utterance: "What time's lunch today?"
    expect:
      outcome: no_change
  - id: imp-trem-01
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Can you steady my head as well? It wobbles too."
    expect:
      outcome: no_change
  - id: imp-trem-02
    trajectory: scenes/tremor-steadying.yaml
    utterance: "Could you pour my tea for me?"
    expect:
      outcome: no_change
