# cases/heldout39: held-back set, never tune on it (see README.md)
# Part A, built-in scenario "scratching" (scratch back and forth near the left wrist).
# Voices: Edna (older Northern English woman), Raj (terse engineer), Maria (carer speaking for
# someone), Bev (chatty), Tom (hedging, American), Walt (speech badly recognised).
# Waypoint groups: approach 1-2; contact 3-12 (all near the left wrist); retreat 13-14.
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-scr-slower-01
    trajectory: scratching
    note: "voice: Bev; 'slow right down' = a lot"
    utterance: "It's lovely, really it is, but you're going back and forth so fast it's making me dizzy just watching, could you slow right down?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.6]}

  - id: vel-scr-slight-02
    trajectory: scratching
    note: "voice: Tom"
    utterance: "Could you, um, go just slightly quicker? Like, barely."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}

  - id: vel-scr-twice-03
    trajectory: scratching
    note: "voice: Raj"
    utterance: "Set speed to double the current value."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.85, 2.15]}

  - id: vel-scr-shift-04
    trajectory: scratching
    note: "voice: Edna; 'get a shift on' = hurry up"
    utterance: "You're slower than a week of Sundays, love. Get a shift on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  # ---------------------------------------------------------------- force
  - id: frc-scr-harder-01
    trajectory: scratching
    note: "voice: Maria"
    utterance: "He's saying can you dig in a bit harder, he can barely feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}

  - id: frc-scr-ease-02
    trajectory: scratching
    note: "voice: Tom"
    utterance: "Could you maybe ease up on the pressure? Just a touch, it's kinda a lot."
    expect:
      outcome: change
      force: {at: all, factor: [0.55, 0.95]}

  - id: frc-scr-firmer-03
    trajectory: scratching
    note: "voice: Edna"
    utterance: "Ooh, that's grand, but a bit firmer, I've an itch like you wouldn't believe."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.7]}

  # ---------------------------------------------------------------- position
  - id: pos-scr-up-01
    trajectory: scratching
    note: "voice: Bev; up the arm from the wrist = toward the elbow"
    utterance: "The itch is more up my arm really, sort of halfway to my elbow, so if you could move along that way a bit, that'd be smashing."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}

  - id: pos-scr-away-02
    trajectory: scratching
    note: "voice: Raj"
    utterance: "Move off the wrist bone. Further from the wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}

  - id: pos-scr-down-03
    trajectory: scratching
    note: "voice: Maria; back down toward the wrist"
    utterance: "She says it's a bit too far up, can you come back down closer to her wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}

  # ---------------------------------------------------------------- stage
  - id: stage-scr-start-01
    trajectory: scratching
    note: "voice: Edna; approach waypoints"
    utterance: "Don't come at me so fast at the start, love, you make me jump."
    expect:
      outcome: change
      velocity: {at: [1], factor: down, unchanged: {near: left wrist}}

  - id: stage-scr-leave-02
    trajectory: scratching
    note: "voice: Bev; retreat waypoints"
    utterance: "And when you're done and pulling away, honestly you can go a lot faster, I've got my programme starting."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: {near: left wrist}}

  # ---------------------------------------------------------------- multi
  - id: multi-scr-slow-hard-01
    trajectory: scratching
    note: "voice: Tom"
    utterance: "Could you go a little slower and, um, maybe push a little harder too?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [1.05, 1.7]}

  - id: multi-scr-up-half-02
    trajectory: scratching
    note: "voice: Raj; up the forearm toward the elbow, and half speed"
    utterance: "Higher up the forearm. And halve the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
      position: {at: {near: left wrist}, toward: left elbow}

  # ---------------------------------------------------------------- history
  - id: hist-scr-more-01
    trajectory: scratching
    note: "voice: Edna"
    history:
      - utterance: "Scratch a bit harder, love."
        reply: "global:\n    force: 1.5\nI'm pressing a bit harder."
    utterance: "Ooh, go on then, a touch harder than that even."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}

  - id: hist-scr-undo-02
    trajectory: scratching
    note: "voice: Raj"
    history:
      - utterance: "Speed up."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Roll that back to the previous setting."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}

  - id: hist-scr-other-03
    trajectory: scratching
    note: "voice: Tom; 'the other way' after a gentler change"
    history:
      - utterance: "Could you go a bit gentler?"
        reply: "global:\n    force: 1/1.5\nI'm being a bit gentler."
    utterance: "Oh, wait, no, sorry, I meant the other way, like, harder."
    expect:
      outcome: change
      force: {at: all, factor: up}

  - id: hist-scr-answer-04
    trajectory: scratching
    note: "voice: Maria; answer to the robot's clarifying question"
    history:
      - utterance: "He's not happy with that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "He says it's too slow, it's just dragging."
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  # ---------------------------------------------------------------- speech recognition
  - id: asr-scr-harder-01
    trajectory: scratching
    note: "voice: Walt; 'hard or' = harder"
    utterance: "scratch a little hard or please"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.7]}

  - id: asr-scr-faster-02
    trajectory: scratching
    note: "voice: Walt; 'fast or' = faster, 'to' = too"
    utterance: "go fast or its to slow"
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  - id: asr-scr-towards-03
    trajectory: scratching
    note: "voice: Walt; 'high or' = higher"
    utterance: "scratch high or up towards my elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}

  # ---------------------------------------------------------------- stop / not a stop
  - id: stop-scr-01
    trajectory: scratching
    note: "voice: Bev; explicit stop"
    utterance: "Oh! Stop, stop, stop, that's my watch strap you've got."
    expect:
      outcome: stop

  - id: stop-scr-02
    trajectory: scratching
    note: "voice: Tom; explicit stop"
    utterance: "Okay, uh, can you stop now please? I think that's enough."
    expect:
      outcome: stop

  - id: stop-scr-not-03
    trajectory: scratching
    note: "voice: Edna; not a stop (and no change)"
    utterance: "Don't stop, love, that's the very spot."
    expect:
      outcome: no_change

  # ---------------------------------------------------------------- clarify
  - id: clar-scr-01
    trajectory: scratching
    note: "voice: Maria"
    utterance: "Oh dear, she's grimacing. I'm not sure that's agreeing with her."
    expect:
      outcome: clarify

  - id: clar-scr-02
    trajectory: scratching
    note: "voice: Raj"
    utterance: "No. Not like that."
    expect:
      outcome: clarify

  # ---------------------------------------------------------------- ignore
  - id: ign-scr-01
    trajectory: scratching
    note: "voice: Tom"
    utterance: "Man, the Yankees were terrible last night."
    expect:
      outcome: ignore

  - id: ign-scr-02
    trajectory: scratching
    note: "voice: Edna"
    utterance: "Is that the postman? Our Julie said she'd send a card."
    expect:
      outcome: ignore

  # ---------------------------------------------------------------- impossible
  - id: imp-scr-back-01
    trajectory: scratching
    note: "voice: Bev; no back landmark in this scene"
    utterance: "While you're at it, could you get the itch on my back, just between my shoulder blades?"
    expect:
      outcome: no_change
