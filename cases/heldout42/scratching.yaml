# cases/heldout42: held-back set, never tune on it (see README.md)
# Part A, built-in scenario "scratching" (back and forth just above the left wrist).
# Voices: an older Yorkshire woman, a terse lab engineer, a carer speaking for a client,
# a chatty American retiree, a hedging Englishman, a badly recognised speaker (asr-).
cases:
  # --- velocity -------------------------------------------------------------------------------
  - id: vel-scr-attacked-01
    trajectory: scratching
    utterance: "Oh honey, that's way too fast, it's like being attacked by a cat."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-scr-halve-02
    trajectory: scratching
    utterance: "Drop the speed to fifty percent of what it is."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.48, 0.52]}
  - id: vel-scr-no-bother-03
    trajectory: scratching
    utterance: "Could you perhaps go just slightly quicker? Only if it's no bother."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-scr-shift-on-04
    trajectory: scratching
    utterance: "That's ever so slow, love, get a shift on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  # --- force ----------------------------------------------------------------------------------
  - id: frc-scr-dig-in-01
    trajectory: scratching
    utterance: "Dig in a bit more, it's right itchy there."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-scr-lighter-02
    trajectory: scratching
    utterance: "He says it's too scratchy, can you go lighter?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-thirty-03
    trajectory: scratching
    utterance: "Force plus thirty percent."
    expect:
      outcome: change
      force: {at: all, factor: [1.25, 1.35]}

  # --- position -------------------------------------------------------------------------------
  - id: pos-scr-higher-up-01
    trajectory: scratching
    utterance: "It's higher up my arm where it itches, love."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-wrist-bone-02
    trajectory: scratching
    utterance: "Could you stay off the wrist bone itself? It's kinda bony and it hurts when you go over it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-lower-down-03
    trajectory: scratching
    utterance: "Um, I think the itch might actually be a little lower down, nearer the wrist?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}

  # --- stage ----------------------------------------------------------------------------------
  - id: stage-scr-approach-01
    trajectory: scratching
    utterance: "Slower on approach."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: {near: left wrist}}
  - id: stage-scr-moving-off-02
    trajectory: scratching
    utterance: "When you're finished and moving off, could you go a bit quicker? He gets impatient."
    expect:
      outcome: change
      velocity: {at: [13], factor: [1.05, 1.6], unchanged: {near: left wrist}}

  # --- several changes ------------------------------------------------------------------------
  - id: multi-scr-slow-press-01
    trajectory: scratching
    utterance: "Could you slow down a little and press a bit harder, hon?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-scr-up-rough-02
    trajectory: scratching
    utterance: "Go a bit further up me arm, and don't be so rough with it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
      force: {at: all, factor: down}

  # --- history --------------------------------------------------------------------------------
  - id: hist-scr-more-01
    trajectory: scratching
    history:
      - utterance: "Increase force."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Again. More."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-scr-put-back-02
    trajectory: scratching
    history:
      - utterance: "Could you speed up a little?"
        reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
    utterance: "Nope, nope, put it back the way it was, that's too much."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-scr-answer-03
    trajectory: scratching
    history:
      - utterance: "Hmm, that's not... I don't know."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "I suppose it's a bit too firm, really."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-scr-other-way-04
    trajectory: scratching
    history:
      - utterance: "Go up my arm a bit, love."
        reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."
    utterance: "No, t'other way, love."
    expect:
      outcome: change
      position: {at: {closest: left elbow, count: 5}, away_from: left elbow}

  # --- speech recognition damage --------------------------------------------------------------
  - id: asr-scr-hard-her-01
    trajectory: scratching
    utterance: "could you scratch hard her"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-hire-02
    trajectory: scratching
    utterance: "can you go hire up my arm"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-slowdown-03
    trajectory: scratching
    utterance: "slowdown a bit its too quick"
    expect:
      outcome: change
      velocity: {at: all, factor: down}

  # --- stop and not-a-stop --------------------------------------------------------------------
  - id: stop-scr-motion-01
    trajectory: scratching
    utterance: "Okay, stop the motion, please."
    expect:
      outcome: stop
  - id: stop-scr-toilet-02
    trajectory: scratching
    utterance: "Can you stop, please? He needs the toilet."
    expect:
      outcome: stop
  - id: stop-scr-dont-stop-03
    trajectory: scratching
    utterance: "Oh don't stop, that's heavenly, right on the spot!"
    expect:
      outcome: no_change

  # --- unclear --------------------------------------------------------------------------------
  - id: clar-scr-not-doing-it-01
    trajectory: scratching
    utterance: "Ooh, that's not doing it for me, love."
    expect:
      outcome: clarify
  - id: clar-scr-pulling-face-02
    trajectory: scratching
    utterance: "Ooh, she's pulling a face at that, she's not keen."
    expect:
      outcome: clarify

  # --- small talk -----------------------------------------------------------------------------
  - id: ign-scr-phoenix-01
    trajectory: scratching
    utterance: "My daughter in Phoenix keeps telling me to get one of these robots."
    expect:
      outcome: ignore
  - id: ign-scr-nervous-02
    trajectory: scratching
    utterance: "Sorry, I'm just a bit nervous, I've never done this before."
    expect:
      outcome: no_change

  # --- impossible -----------------------------------------------------------------------------
  - id: imp-scr-my-back-01
    trajectory: scratching
    utterance: "While you're at it, love, could you do me back? It's been itching all week."
    expect:
      outcome: no_change
