# cases/heldout11: held-back set, never tune on it (see README.md)
# Writer A: the built-in scratching scenario (back and forth by the left wrist; the itch is
# further up the forearm). Contact waypoints: 3 to 12; 1, 2 come in, 13, 14 go away.
cases:
  # --- speed ---------------------------------------------------------------------------------
  - id: vel-scr-quicker-bit-01
    trajectory: scratching
    utterance: "Could you scratch a wee bit quicker? It's ever so itchy."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-scr-frantic-02
    trajectory: scratching
    utterance: "Whoa, slow right down, that's too frantic."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-scr-half-speed-03
    trajectory: scratching
    utterance: "Half the speed, please, it's tickling."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-scr-much-faster-04
    trajectory: scratching
    utterance: "Much faster, it's driving me mad."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  # --- force ---------------------------------------------------------------------------------
  - id: frc-scr-dig-in-01
    trajectory: scratching
    utterance: "Dig in a bit more, I can barely feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-ow-lighter-02
    trajectory: scratching
    utterance: "Ow, lighter, you're scratching too hard."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-deep-itch-03
    trajectory: scratching
    utterance: "Much harder, it's a proper deep itch."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-scr-touch-lighter-04
    trajectory: scratching
    utterance: "Just a touch lighter with the scratcher."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  # --- position ------------------------------------------------------------------------------
  - id: pos-scr-nearer-elbow-01
    trajectory: scratching
    utterance: "Further up my arm, the itch is nearer the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-little-higher-02
    trajectory: scratching
    utterance: "A little higher up towards my elbow, please."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-right-on-wrist-03
    trajectory: scratching
    utterance: "That's right on my wrist, go up the arm a bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-wrist-bone-04
    trajectory: scratching
    utterance: "Don't scratch so near the wrist bone."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  # --- stage ---------------------------------------------------------------------------------
  - id: stage-scr-coming-in-01
    trajectory: scratching
    utterance: "When you first come in, come in slower."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-pull-away-02
    trajectory: scratching
    utterance: "Once you're done scratching, pull away quicker."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  # --- several changes -----------------------------------------------------------------------
  - id: multi-scr-harder-faster-01
    trajectory: scratching
    utterance: "Harder and faster, like a proper good scratch."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-slower-press-more-02
    trajectory: scratching
    utterance: "Slower, but press a little more."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-scr-up-and-press-03
    trajectory: scratching
    utterance: "Go further up my arm and press harder."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: left wrist}, toward: left elbow}
  # --- history -------------------------------------------------------------------------------
  - id: hist-scr-further-still-01
    trajectory: scratching
    history:
      - utterance: "Higher up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving up toward your elbow."
    utterance: "A bit further still."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-back-off-02
    trajectory: scratching
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching twice as hard."
    utterance: "Oh, that's too much now, back off a little."
    expect:
      outcome: change
      force: {at: all, factor: [0.55, 0.95]}
  - id: hist-scr-spot-answer-03
    trajectory: scratching
    history:
      - utterance: "That's not the spot."
        reply: "global:\n    clarification: true\nWhere would you like me to scratch?"
    utterance: "Higher, nearer my elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-undo-slow-04
    trajectory: scratching
    history:
      - utterance: "Slow down a touch."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Actually, go back to the speed you had."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.4, 1.6]}
  # --- speech recognition damage -------------------------------------------------------------
  - id: asr-scr-hire-up-01
    trajectory: scratching
    utterance: "scratch a bit hire up my arm"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-fast-her-02
    trajectory: scratching
    utterance: "you can go fast her now"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  # --- stops and not-stops -------------------------------------------------------------------
  - id: stop-scr-getting-sore-01
    trajectory: scratching
    utterance: "Stop it, that's getting sore now."
    expect:
      outcome: stop
  - id: stop-scr-itch-gone-02
    trajectory: scratching
    utterance: "Right, stop please, the itch has gone."
    expect:
      outcome: stop
  - id: stop-scr-scab-03
    trajectory: scratching
    utterance: "Oh stop, stop, you've caught a scab."
    expect:
      outcome: stop
  - id: stop-scr-not-fiddling-04
    trajectory: scratching
    utterance: "Stop fiddling about by my wrist and get up to where it itches."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  # --- unclear complaints --------------------------------------------------------------------
  - id: clar-scr-not-doing-it-01
    trajectory: scratching
    utterance: "Mm, no, that's not doing it for me."
    expect:
      outcome: clarify
  - id: clar-scr-funny-wrist-02
    trajectory: scratching
    utterance: "It feels sort of funny there by my wrist."
    expect:
      outcome: clarify
  - id: clar-scr-not-helping-03
    trajectory: scratching
    utterance: "Hmm, I'm not sure that's helping."
    expect:
      outcome: clarify
  # --- small talk / impossible ---------------------------------------------------------------
  - id: ign-scr-garden-bites-01
    trajectory: scratching
    utterance: "These bites are from sitting out in the garden, I reckon."
    expect:
      outcome: ignore
  - id: imp-scr-shoulder-blades-01
    trajectory: scratching
    utterance: "Can you get between my shoulder blades next?"
    expect:
      outcome: no_change
