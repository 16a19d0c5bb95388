# cases/heldout51: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: bathing (wipe the left forearm, wrist -> elbow, four strokes).
# Waypoints: approach 1-2; wrist contact 3, 7, 11, 15; elbow contact 4, 8, 12, 16;
# lift/return between strokes 5-6, 9-10, 13-14; final retreat 17-19.
# Voices (notes): Edna (older Yorkshire woman), Raj (terse lab engineer), Carol (carer speaking
# for her mother / client), Tommy (chatty American retiree), Priya (hedges a lot),
# Glen (speech badly recognised; the transcript is what the recogniser produced).
cases:
  # ---- velocity ------------------------------------------------------------------------------
  - id: vel-bath-slower-01
    note: Edna
    trajectory: bathing
    utterance: "Ooh, steady on, love, you're going at it like a train. Slow yourself down a bit."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-faster-02
    note: Raj
    trajectory: bathing
    utterance: "Run it at one and a half times the current speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.45, 1.55]}
  - id: vel-bath-elbow-03
    note: Priya
    trajectory: bathing
    utterance: "Um, I think maybe you could go a little slower when you're around my elbow? If that's alright."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: [0.6, 0.95], unchanged: {near: left wrist}}

  # ---- force ---------------------------------------------------------------------------------
  - id: frc-bath-harder-01
    note: Tommy (idiom, global)
    trajectory: bathing
    utterance: "You know, I've been scrubbing my own arms for eighty-some years and I can tell you that cloth is barely touching me. Put some elbow grease into it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-wrist-02
    note: Carol
    trajectory: bathing
    utterance: "She's got thin skin round her wrist, could you go lighter there for her?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-rough-03
    note: Edna
    trajectory: bathing
    utterance: "Eh, that's far too rough, you'll have the skin off me!"
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}

  # ---- position ------------------------------------------------------------------------------
  - id: pos-bath-closer-elbow-01
    note: Tommy
    trajectory: bathing
    utterance: "When you get up to the elbow end you're not quite reaching it, come in closer to my elbow."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-away-wrist-02
    note: Priya
    trajectory: bathing
    utterance: "Could you maybe not come quite so close to my wrist? I'd rather you kept a bit of distance."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-past-elbow-03
    note: Raj (up the chain past the elbow)
    trajectory: bathing
    utterance: "Extend the stroke past the elbow toward the shoulder."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-down-arm-04
    note: Carol (down the chain, from the elbow end)
    trajectory: bathing
    utterance: "You're going too high up his arm, bring it back down nearer the wrist."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}

  # ---- stage ---------------------------------------------------------------------------------
  - id: stage-bath-approach-01
    note: Edna (approach)
    trajectory: bathing
    utterance: "When you first come over to me, come in a bit slower, you made me jump."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-retreat-02
    note: Raj (final retreat)
    trajectory: bathing
    utterance: "On the final retract, double the speed."
    expect:
      outcome: change
      velocity: {at: [18], factor: [1.9, 2.1], unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}

  # ---- multi ---------------------------------------------------------------------------------
  - id: multi-bath-01
    note: Tommy (global speed + local force)
    trajectory: bathing
    utterance: "Okay, couple of things: you can speed the whole thing up some, and ease off the pressure on my elbow, it's my bad one."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-02
    note: Priya
    trajectory: bathing
    utterance: "Maybe a touch slower, and, um, slightly firmer? Sorry, I know that's two things."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [1.05, 1.6]}

  # ---- history -------------------------------------------------------------------------------
  - id: hist-bath-more-01
    note: Edna
    trajectory: bathing
    history:
      - utterance: "Go a bit gentler, love."
        reply: "global:\n    force: 1/1.5\nI'm being a bit gentler."
    utterance: "Go on, a bit more than that yet."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-bath-undo-02
    note: Raj
    trajectory: bathing
    history:
      - utterance: "Increase force 50 percent."
        reply: "global:\n    force: 1.5\nI'm pressing 50 percent harder."
    utterance: "Scratch that last one, force back to where it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.62, 0.72]}
  - id: hist-bath-meant-03
    note: Carol (correction of the landmark)
    trajectory: bathing
    history:
      - utterance: "Go easier on her wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
    utterance: "Sorry, no, it's her elbow that's sore, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: hist-bath-answer-04
    note: Tommy (answer to a clarifying question)
    trajectory: bathing
    history:
      - utterance: "Hmm, I don't know about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Well, it's just so darn slow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  # ---- speech recognition --------------------------------------------------------------------
  - id: asr-bath-harder-01
    note: Glen ("press a little harder, please")
    trajectory: bathing
    utterance: "press a little hard her please"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-bath-wrist-02
    note: Glen ("be gentler round my wrist")
    trajectory: bathing
    utterance: "be gentle or round my rest"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-elbow-03
    note: Glen ("can you go slower at the elbow part", a dropped word)
    trajectory: bathing
    utterance: "can you go slower the elbow part"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}

  # ---- stop ----------------------------------------------------------------------------------
  - id: stop-bath-01
    note: Edna
    trajectory: bathing
    utterance: "Stop! Stop it, you're hurting me."
    expect:
      outcome: stop
  - id: stop-bath-02
    note: Priya
    trajectory: bathing
    utterance: "Sorry, could you stop for a moment, please?"
    expect:
      outcome: stop
  - id: stop-bath-not-03
    note: "Tommy (not a stop: a force change at the wrist)"
    trajectory: bathing
    utterance: "Stop being so heavy-handed with my wrist, would you?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}

  # ---- clarify -------------------------------------------------------------------------------
  - id: clar-bath-01
    note: Priya
    trajectory: bathing
    utterance: "Hmm, I'm not sure I like how that feels."
    expect:
      outcome: clarify
  - id: clar-bath-02
    note: Edna (landmark named, nothing to change named)
    trajectory: bathing
    utterance: "Ooh, that elbow doesn't feel right, love."
    expect:
      outcome: clarify

  # ---- ignore --------------------------------------------------------------------------------
  - id: ign-bath-01
    note: Tommy
    trajectory: bathing
    utterance: "My late wife used to say I had the hairiest arms in Ohio."
    expect:
      outcome: ignore
  - id: ign-bath-02
    note: Carol (speaking to her mother, not the robot)
    trajectory: bathing
    utterance: "Mum, your Darren's ringing later, remind me to charge your phone."
    expect:
      outcome: ignore

  # ---- impossible ----------------------------------------------------------------------------
  - id: imp-bath-01
    note: Edna (no soap control)
    trajectory: bathing
    utterance: "Can you put a drop more soap on that cloth?"
    expect:
      outcome: no_change
