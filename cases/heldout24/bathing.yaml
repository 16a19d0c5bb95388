# cases/heldout24: held-back set, never tune on it (see README.md)

cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    utterance: "I wonder if you could go a wee bit slower, dear? I can't keep up with you."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-bath-elbow-02
    trajectory: bathing
    utterance: "Take it slower when you go round her elbow, she's got arthritis in it."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: vel-bath-lot-03
    trajectory: bathing
    utterance: "This is painfully slow. Can you go a lot quicker?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: frc-bath-rough-01
    trajectory: bathing
    utterance: "Ooh, that's a bit rough on my skin."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-bath-wrist-02
    trajectory: bathing
    utterance: "Go easy on the pressure at my wrist, that's where I had the fracture."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-touch-03
    trajectory: bathing
    utterance: "Just a touch more pressure with the flannel, please."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: pos-bath-wrist-01
    trajectory: bathing
    utterance: "Keep off my wrist a little, it's still tender from where the drip was."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-elbow-02
    trajectory: bathing
    utterance: "You keep missing the crease of my elbow, get in a bit closer there."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-shoulder-03
    trajectory: bathing
    utterance: "Can you carry on a bit further up, up towards my shoulder, please?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: stage-bath-leave-01
    trajectory: bathing
    utterance: "When you've finished and you're pulling away, you can go faster."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-start-02
    trajectory: bathing
    utterance: "Come at me a bit slower at the start, it makes me jumpy when you swoop in like that."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-01
    trajectory: bathing
    utterance: "Slower and gentler, please, it's all a bit much for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-02
    trajectory: bathing
    utterance: "Speed up a little, but be gentler on my elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-03
    trajectory: bathing
    utterance: "Press a bit firmer on my wrist, and don't come so close to my elbow."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: up, unchanged: {near: left elbow}}
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: hist-bath-bitmore-01
    trajectory: bathing
    history:
      - utterance: "Could you be a bit gentler?"
        reply: "global:\n    force: 1/1.5\nI'll be a little gentler."
    utterance: "Oh, a smidge more than that, pet."
    expect:
      outcome: change
      force: {at: all, factor: [0.5, 0.95]}
  - id: hist-bath-undo-02
    trajectory: bathing
    history:
      - utterance: "Go faster, would you?"
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "No, that's too quick now, put it back how it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.6]}
  - id: hist-bath-answer-03
    trajectory: bathing
    history:
      - utterance: "Something's not right at my elbow."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your elbow?"
    utterance: "You're going at it too hard, like you're scrubbing a pan."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-meant-04
    trajectory: bathing
    history:
      - utterance: "Gentler on my wrist, please."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "No, sorry, I meant my elbow, not my wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: asr-bath-slow-01
    trajectory: bathing
    utterance: "go slow her please"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-gentle-02
    trajectory: bathing
    utterance: "be more jen tell around my risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-forearm-03
    trajectory: bathing
    utterance: "you can press a bit hard her on my four arm"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: stop-bath-01
    trajectory: bathing
    utterance: "Stop! Ow, stop, that's really hurting me."
    expect:
      outcome: stop
  - id: stop-bath-notstop-02
    trajectory: bathing
    utterance: "Stop scrubbing so hard at my elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: stop-bath-notstop-03
    trajectory: bathing
    utterance: "Don't stop, you're doing fine, just carry on."
    expect:
      outcome: ignore
  - id: clar-bath-01
    trajectory: bathing
    utterance: "Ooh, no, I'm not keen on that at all."
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    utterance: "That feels a bit funny round my wrist."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    utterance: "My grandson's coming round later with the little one."
    expect:
      outcome: ignore
  - id: ign-bath-02
    trajectory: bathing
    utterance: "Mum, do you want the telly on after this?"
    expect:
      outcome: ignore
  - id: imp-bath-01
    trajectory: bathing
    utterance: "Can you make the water a bit warmer? It's freezing."
    expect:
      outcome: no_change
