# cases/heldout25: held-back set, never tune on it (see README.md)
# Built-in bathing scenario: wiping the left forearm, wrist to elbow, four strokes.
cases:
  # --- velocity -------------------------------------------------------------------------------
  - id: vel-bath-carer-slower-01
    trajectory: bathing
    utterance: "She's finding it a bit quick, could you slow down a touch for her?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-bath-get-a-move-on-02
    trajectory: bathing
    utterance: "Honestly, you can get a move on, love, I won't break."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-bath-tender-elbow-03
    trajectory: bathing
    utterance: "Take it slower round my elbow, it's a bit tender there."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}

  # --- force ----------------------------------------------------------------------------------
  - id: frc-bath-rough-skin-01
    trajectory: bathing
    utterance: "Ooh, my skin's ever so thin these days, that cloth feels a bit rough."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-bath-scrub-harder-02
    trajectory: bathing
    utterance: "You can scrub a good deal harder than that, I can barely feel the cloth."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-bath-arthritic-wrist-03
    trajectory: bathing
    utterance: "Go easy on the pressure at my wrist, I've got arthritis there."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}

  # --- position -------------------------------------------------------------------------------
  - id: pos-bath-toward-shoulder-01
    trajectory: bathing
    utterance: "Could you carry on further up, towards my shoulder?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-graze-elbow-02
    trajectory: bathing
    utterance: "Keep the cloth off my elbow, there's a graze on it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}

  # --- stage ----------------------------------------------------------------------------------
  - id: stage-bath-first-approach-01
    trajectory: bathing
    utterance: "When you're first coming over to me, go a bit slower, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.6, 0.95], unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-heading-back-02
    trajectory: bathing
    utterance: "When the washing's all done and you're heading back, no need to dawdle."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}

  # --- several changes ------------------------------------------------------------------------
  - id: multi-bath-slow-heavy-01
    trajectory: bathing
    utterance: "Slower, and not so heavy-handed please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-fast-gentle-elbow-02
    trajectory: bathing
    utterance: "Speed up overall, but be gentler when you get to my elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-firmer-slow-wrist-03
    trajectory: bathing
    utterance: "A little firmer all over, and slow right down around the wrist."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      velocity: {at: {near: left wrist}, factor: [0.33, 0.6], unchanged: {near: left elbow}}

  # --- history --------------------------------------------------------------------------------
  - id: hist-bath-bit-more-01
    trajectory: bathing
    history:
      - utterance: "Go a bit slower."
        reply: "global:\n    velocity: 1/1.3\nI'm slowing down a little."
    utterance: "Nearly there, a wee bit more."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-bath-undo-wrist-02
    trajectory: bathing
    history:
      - utterance: "Gentler on my wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "Actually, put it back how it was, I couldn't feel it at all."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.5, 2.2], unchanged: {near: left elbow}}
  - id: hist-bath-answer-too-fast-03
    trajectory: bathing
    history:
      - utterance: "That doesn't feel nice."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's just going much too fast for me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: hist-bath-meant-elbow-04
    trajectory: bathing
    history:
      - utterance: "Slow down at my wrist."
        reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down at your wrist."
    utterance: "Sorry love, wrong joint, it's the elbow I meant."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down}

  # --- speech-recognition damage --------------------------------------------------------------
  - id: asr-bath-speed-of-01
    trajectory: bathing
    utterance: "speed of a bit please"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-bath-jen-tell-risk-02
    trajectory: bathing
    utterance: "bit more jen tool around the risk please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-buy-elbow-03
    trajectory: bathing
    utterance: "slow down buy my elbow"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}

  # --- stops and things that are not stops ----------------------------------------------------
  - id: stop-bath-stinging-01
    trajectory: bathing
    utterance: "Stop! That flannel's stinging my cut."
    expect:
      outcome: stop
  - id: stop-bath-need-loo-02
    trajectory: bathing
    utterance: "Can you stop now please, I need the loo."
    expect:
      outcome: stop
  - id: stop-bath-not-rubbing-03
    trajectory: bathing
    utterance: "Will you stop rubbing away at me like you're cleaning a pan?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-bath-dont-stop-04
    trajectory: bathing
    utterance: "No, keep going, I didn't mean for you to stop."
    expect:
      outcome: ignore

  # --- unclear --------------------------------------------------------------------------------
  - id: clar-bath-not-quite-01
    trajectory: bathing
    utterance: "Hmm, that doesn't feel quite right."
    expect:
      outcome: clarify
  - id: clar-bath-elbow-wrong-02
    trajectory: bathing
    utterance: "Something's not right with my elbow."
    expect:
      outcome: clarify

  # --- small talk -----------------------------------------------------------------------------
  - id: ign-bath-daughter-tea-01
    trajectory: bathing
    utterance: "My daughter's coming round for tea later."
    expect:
      outcome: ignore
  - id: ign-bath-achy-weather-02
    trajectory: bathing
    utterance: "I've been so achy since the weather turned."
    expect:
      outcome: ignore

  # --- impossible -----------------------------------------------------------------------------
  - id: imp-bath-warmer-water-01
    trajectory: bathing
    utterance: "The water's gone a bit cold, can you warm it up for me?"
    expect:
      outcome: no_change
  - id: imp-bath-knees-next-02
    trajectory: bathing
    utterance: "Do my knees next while you're at it."
    expect:
      outcome: no_change
