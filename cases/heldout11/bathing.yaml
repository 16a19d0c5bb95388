# cases/heldout11: held-back set, never tune on it (see README.md)
# Writer A: the built-in bathing scenario (wipe the left forearm, wrist to elbow, four strokes).
# Contact waypoints: 3, 4, 7, 8, 11, 12, 15, 16 (odd ones by the wrist, even ones by the elbow).
cases:
  # --- speed ---------------------------------------------------------------------------------
  - id: vel-bath-slower-bit-01
    trajectory: bathing
    utterance: "Could you slow down a bit? It's going a touch quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-bath-get-a-move-on-02
    trajectory: bathing
    utterance: "You can get a move on, love, I haven't got all day."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-bath-lot-faster-03
    trajectory: bathing
    utterance: "This is taking ages, go a lot faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-bath-elbow-tender-04
    trajectory: bathing
    utterance: "Take it slower over my elbow, it's tender there."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  # --- force ---------------------------------------------------------------------------------
  - id: frc-bath-proper-scrub-01
    trajectory: bathing
    utterance: "You're barely touching me, give it a proper scrub."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-ease-off-02
    trajectory: bathing
    utterance: "Ease off the pressure a little, my skin's gone quite thin."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-bath-wrist-bone-03
    trajectory: bathing
    utterance: "Go softer round the wrist, the bone sticks out there."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-lot-firmer-04
    trajectory: bathing
    utterance: "A lot firmer, I can hardly feel the flannel."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-bath-elbow-grubby-05
    trajectory: bathing
    utterance: "Press a little harder near the elbow, that's where it gets grubby."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [1.05, 1.6], unchanged: {near: left wrist}}
  # --- position ------------------------------------------------------------------------------
  - id: pos-bath-off-wrist-01
    trajectory: bathing
    utterance: "Keep the cloth off my wrist a bit more, it's sore there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-past-elbow-02
    trajectory: bathing
    utterance: "Can you wash a bit higher, past the elbow towards my shoulder?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-nearer-elbow-03
    trajectory: bathing
    utterance: "Come in closer to my elbow when you wipe."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  # --- stage ---------------------------------------------------------------------------------
  - id: stage-bath-between-strokes-01
    trajectory: bathing
    utterance: "Speed up when you're lifting off and going back for the next wipe."
    expect:
      outcome: change
      velocity: {at: [5, 6, 9, 10, 13, 14], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-leaving-02
    trajectory: bathing
    utterance: "At the very end, when you take the cloth away, go nice and slow."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-coming-in-03
    trajectory: bathing
    utterance: "Take your time coming in at the start, I get a bit jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  # --- several changes -----------------------------------------------------------------------
  - id: multi-bath-slow-soft-01
    trajectory: bathing
    utterance: "Slower, and not so rough either."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-quick-easy-wrist-02
    trajectory: bathing
    utterance: "Quicker overall, but go easy on the pressure at my wrist."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  # --- history -------------------------------------------------------------------------------
  - id: hist-bath-more-force-01
    trajectory: bathing
    history:
      - utterance: "Scrub harder."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Bit more than that, even."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: hist-bath-clarified-wrist-02
    trajectory: bathing
    history:
      - utterance: "Ooh, I'm not keen on that."
        reply: "global:\n    clarification: true\nWhat aren't you keen on?"
    utterance: "It's rubbing too hard on my wrist bone."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: hist-bath-meant-elbow-03
    trajectory: bathing
    history:
      - utterance: "Softer on my wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "Sorry, not the wrist, I meant my elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  # --- speech recognition damage -------------------------------------------------------------
  - id: asr-bath-rest-01
    trajectory: bathing
    utterance: "be more gentle on my rest please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-hard-her-02
    trajectory: bathing
    utterance: "press hard her by my elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  # --- stops and not-stops -------------------------------------------------------------------
  - id: stop-bath-sore-bit-01
    trajectory: bathing
    utterance: "Stop, stop, you're on my sore patch!"
    expect:
      outcome: stop
  - id: stop-bath-loo-02
    trajectory: bathing
    utterance: "Please stop now, I need the loo."
    expect:
      outcome: stop
  - id: stop-bath-thatll-do-03
    trajectory: bathing
    utterance: "Okay, that'll do, you can stop."
    expect:
      outcome: stop
  - id: stop-bath-not-scrubbing-04
    trajectory: bathing
    utterance: "Stop scrubbing so hard, you'll have my skin off."
    expect:
      outcome: change
      force: {at: all, factor: down}
  # --- unclear complaints --------------------------------------------------------------------
  - id: clar-bath-not-how-01
    trajectory: bathing
    utterance: "Hmm, that's not quite how I like it."
    expect:
      outcome: clarify
  - id: clar-bath-elbow-odd-02
    trajectory: bathing
    utterance: "Something feels a bit odd around my elbow."
    expect:
      outcome: clarify
  - id: clar-bath-oh-dear-03
    trajectory: bathing
    utterance: "Oh dear, no, that's not right at all."
    expect:
      outcome: clarify
  # --- small talk / impossible ---------------------------------------------------------------
  - id: ign-bath-daughter-01
    trajectory: bathing
    utterance: "My daughter usually does this for me on a Sunday."
    expect:
      outcome: ignore
  - id: imp-bath-water-cold-01
    trajectory: bathing
    utterance: "The water's gone cold, can you warm it up?"
    expect:
      outcome: no_change
