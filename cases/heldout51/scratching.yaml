# cases/heldout51: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: scratching (back and forth near the left wrist).
# Waypoints: approach 1-2; contact 3-12 (all near the left wrist); retreat 13-14.
# Voices (notes): Edna (older Yorkshire woman), Raj (terse lab engineer), Carol (carer speaking
# for her mother / client), Tommy (chatty American retiree), Priya (hedges a lot),
# Glen (speech badly recognised; the transcript is what the recogniser produced).
cases:
  # ---- velocity ------------------------------------------------------------------------------
  - id: vel-scr-faster-01
    note: Edna
    trajectory: scratching
    utterance: "Get a move on, love, I'll be sat here all day at this rate."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-scr-slower-02
    note: Carol
    trajectory: scratching
    utterance: "He'd like it a fair bit slower, he says it's making him giddy watching it."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-scr-third-03
    note: Raj
    trajectory: scratching
    utterance: "Drop the speed by about a third."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.72]}

  # ---- force ---------------------------------------------------------------------------------
  - id: frc-scr-harder-01
    note: Tommy
    trajectory: scratching
    utterance: "Ah, that's not doing a thing for me, buddy, you gotta really dig in there, I've got an itch like you wouldn't believe."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-softer-02
    note: Priya
    trajectory: scratching
    utterance: "Could it be, um, just slightly softer? It's a tiny bit scratchy. Well, I suppose it is scratching."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-scr-much-03
    note: Edna
    trajectory: scratching
    utterance: "Go on, a lot harder than that, it's like being tickled with a feather."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}

  # ---- position ------------------------------------------------------------------------------
  - id: pos-scr-up-arm-01
    note: "Carol (up the chain: wrist -> elbow)"
    trajectory: scratching
    utterance: "The itch is further up her arm than that, can you work your way up a bit?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-toward-wrist-02
    note: Tommy
    trajectory: scratching
    utterance: "You're kinda off to the side of where it itches. It's right by my wrist bone, get in closer to the wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: pos-scr-away-wrist-03
    note: Priya
    trajectory: scratching
    utterance: "I'd, um, prefer if you weren't quite so near my wrist, if possible?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-toward-elbow-04
    note: Raj
    trajectory: scratching
    utterance: "Shift the scratch area toward the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}

  # ---- stage ---------------------------------------------------------------------------------
  - id: stage-scr-approach-01
    note: Tommy (approach)
    trajectory: scratching
    utterance: "The part where you come over to me is real slow, you can hustle that bit."
    expect:
      outcome: change
      velocity: {at: [2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-retreat-02
    note: Edna (retreat)
    trajectory: scratching
    utterance: "When you've done scratching, take it slow going back, don't go flinging it about."
    expect:
      outcome: change
      velocity: {at: [13], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}

  # ---- multi ---------------------------------------------------------------------------------
  - id: multi-scr-01
    note: Raj
    trajectory: scratching
    utterance: "Cut speed in half and double the contact force."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.48, 0.52]}
      force: {at: all, factor: [1.9, 2.1]}
  - id: multi-scr-02
    note: Carol
    trajectory: scratching
    utterance: "She'd like it a bit quicker but lighter as well."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: all, factor: down}

  # ---- history -------------------------------------------------------------------------------
  - id: hist-scr-more-01
    note: Tommy
    trajectory: scratching
    history:
      - utterance: "Harder, please."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Even more, don't be shy."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-scr-other-way-02
    note: Priya
    trajectory: scratching
    history:
      - utterance: "Maybe a little faster?"
        reply: "global:\n    velocity: 1.3\nI'm going a little faster."
    utterance: "Oh, sorry, I think I meant the other way, actually."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-scr-answer-03
    note: Edna (answer to a clarifying question)
    trajectory: scratching
    history:
      - utterance: "Eh, that's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It wants to be lighter, like, it's scratching me raw."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-scr-back-off-04
    note: Carol
    trajectory: scratching
    history:
      - utterance: "Go closer to her wrist."
        reply: "left wrist:\n    attract: 2.0\nI'm moving closer to her wrist."
    utterance: "That's too close to her wrist now, move back out a little."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}

  # ---- speech recognition --------------------------------------------------------------------
  - id: asr-scr-speed-01
    note: Glen ("speed up a bit, please")
    trajectory: scratching
    utterance: "can you speed of a little bit"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-harder-02
    note: Glen ("scratch harder")
    trajectory: scratching
    utterance: "scratch hard are"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-up-arm-03
    note: Glen ("move higher up my arm")
    trajectory: scratching
    utterance: "move higher up Mai arm"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}

  # ---- stop ----------------------------------------------------------------------------------
  - id: stop-scr-01
    note: Tommy
    trajectory: scratching
    utterance: "Whoa whoa whoa, stop, stop!"
    expect:
      outcome: stop
  - id: stop-scr-02
    note: Carol
    trajectory: scratching
    utterance: "Can you stop please, she's had enough now."
    expect:
      outcome: stop
  - id: stop-scr-not-03
    note: "Edna (not a stop: a force change)"
    trajectory: scratching
    utterance: "Stop being so soft with it, scratch harder, love."
    expect:
      outcome: change
      force: {at: all, factor: up}

  # ---- clarify -------------------------------------------------------------------------------
  - id: clar-scr-01
    note: Tommy
    trajectory: scratching
    utterance: "Eh, that ain't quite it."
    expect:
      outcome: clarify
  - id: clar-scr-02
    note: Priya (landmark named, nothing to change named)
    trajectory: scratching
    utterance: "Hmm, something about it near my wrist is a bit... I don't know."
    expect:
      outcome: clarify

  # ---- ignore --------------------------------------------------------------------------------
  - id: ign-scr-01
    note: Edna
    trajectory: scratching
    utterance: "Them midges have had a right go at me this summer."
    expect:
      outcome: ignore
  - id: ign-scr-02
    note: Raj (to a colleague)
    trajectory: scratching
    utterance: "Can someone check the camera's still recording?"
    expect:
      outcome: no_change

  # ---- impossible ----------------------------------------------------------------------------
  - id: imp-scr-01
    note: Carol (no ankle in the scene)
    trajectory: scratching
    utterance: "After this, could you do the itch on her ankle?"
    expect:
      outcome: no_change
