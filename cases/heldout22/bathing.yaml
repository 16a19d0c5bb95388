# cases/heldout22: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-rushing-01
    trajectory: bathing
    utterance: "Ooh, not so quick, love, you're rushing me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-chopchop-02
    trajectory: bathing
    utterance: "Chop chop, I'd like to be dressed before the news comes on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-bath-hair-03
    trajectory: bathing
    utterance: "Could you slow down just a hair?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-bath-wrist-04
    trajectory: bathing
    utterance: "Take it slower round her wrist, she's got arthritis there."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-elbowgrease-01
    trajectory: bathing
    utterance: "You're barely touching me, put a bit more elbow grease into it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-elbow-02
    trajectory: bathing
    utterance: "Ease off the pressure around the elbow, there's a sore spot."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: pos-bath-offwrist-01
    trajectory: bathing
    utterance: "Could you keep the flannel off my wrist, that's where the drip went in."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-towardelbow-02
    trajectory: bathing
    utterance: "Can you wash a bit more towards my elbow?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-bath-shoulder-03
    trajectory: bathing
    utterance: "Go right on up to the shoulder, that bit never gets done."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: stage-bath-firstcome-01
    trajectory: bathing
    utterance: "When you first come over to me, come a bit slower, you gave me quite a fright."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-leaving-02
    trajectory: bathing
    utterance: "Once you've finished and you're pulling away, you can speed up."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-kitchenfloor-01
    trajectory: bathing
    utterance: "Slower and softer, please, I'm not a kitchen floor."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-scopes-02
    trajectory: bathing
    utterance: "Bit quicker overall, but go easy on the pressure at my wrist."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: multi-bath-firmer-away-03
    trajectory: bathing
    utterance: "Press a little firmer, and don't come so close to my elbow."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: hist-bath-morethanthat-01
    trajectory: bathing
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Bit more than that, actually."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: hist-bath-backhowitwas-02
    trajectory: bathing
    history:
      - utterance: "Press harder on my arm."
        reply: "left wrist:\n    force: 2.0\nleft elbow:\n    force: 2.0\nI'm pressing harder on your arm."
    utterance: "No, no, that's too much, go back to how you had it."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-bath-answer-03
    trajectory: bathing
    history:
      - utterance: "That doesn't feel right at my elbow."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
    utterance: "You're pressing too hard there."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-opposite-04
    trajectory: bathing
    history:
      - utterance: "Move a bit closer to my elbow."
        reply: "left elbow:\n    attract: 1.5\nI'm moving a little closer to your elbow."
    utterance: "Sorry, I meant the opposite direction."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: asr-bath-softher-01
    trajectory: bathing
    utterance: "can you go soft her on my rest its sore"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-fasther-02
    trajectory: bathing
    utterance: "could you go a tad fast her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-bath-elbows-03
    trajectory: bathing
    utterance: "slow down at the elbows its aching"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: stop-bath-hurting-01
    trajectory: bathing
    utterance: "Stop! Stop, that's hurting me."
    expect:
      outcome: stop
  - id: stop-bath-loo-02
    trajectory: bathing
    utterance: "Please stop a minute, I need the loo."
    expect:
      outcome: stop
  - id: stop-bath-scrubbing-03
    trajectory: bathing
    utterance: "Stop scrubbing so hard, would you."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-bath-carryon-04
    trajectory: bathing
    utterance: "No need to stop, carry on, you're doing fine."
    expect:
      outcome: ignore
  - id: clar-bath-funnyfeeling-01
    trajectory: bathing
    utterance: "Ooh, I don't know about this, it's a funny sort of feeling."
    expect:
      outcome: clarify
  - id: clar-bath-wrist-02
    trajectory: bathing
    utterance: "Something's not quite right with my wrist."
    expect:
      outcome: clarify
  - id: ign-bath-daughter-01
    trajectory: bathing
    utterance: "My daughter's popping round after lunch."
    expect:
      outcome: ignore
  - id: imp-bath-water-01
    trajectory: bathing
    utterance: "Could you make the water a bit warmer for me?"
    expect:
      outcome: no_change
