# cases/heldout39: held-back set, never tune on it (see README.md)
# Part A, built-in scenario "feeding" (bowl to mouth, three times, slowly).
# Voices: Edna (older Northern English woman), Raj (terse engineer), Maria (carer speaking for
# someone), Bev (chatty), Tom (hedging, American), Walt (speech badly recognised).
# Waypoint groups: scoop 3,4,10,11,17,18 (near the bowl); mouth 7,14,21; trip to the mouth
# 5-6, 12-13, 19-20; back from the mouth 8-9, 15-16, 22-23.
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-feed-quicker-01
    trajectory: feeding
    note: "voice: Edna"
    utterance: "Eeh, you're ever so slow, love, I'll be here till teatime. Bit quicker, eh?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  - id: vel-feed-mouth-02
    trajectory: feeding
    note: "voice: Tom"
    utterance: "Could you slow down when you get close to my mouth? It kinda freaks me out."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}

  - id: vel-feed-percent-03
    trajectory: feeding
    note: "voice: Raj; 40 percent slower = x0.6"
    utterance: "Reduce speed by forty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.57, 0.63]}

  - id: vel-feed-glass-04
    trajectory: feeding
    note: "voice: Maria"
    utterance: "Dad says you can go a fair bit faster, he's not made of glass."
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  # ---------------------------------------------------------------- force
  - id: frc-feed-scoop-01
    trajectory: feeding
    note: "voice: Bev; force at the bowl only (decayed: 0.83-0.96 of the change)"
    utterance: "When you scoop, could you be a bit firmer about it? You're leaving half of it behind, and it's the apple one, my favourite."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.05, 1.8], unchanged: {near: mouth}}

  - id: frc-feed-lips-02
    trajectory: feeding
    note: "voice: Edna; lips = mouth"
    utterance: "Not so hard against me lips with that spoon, love."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}

  - id: frc-feed-bowl-half-03
    trajectory: feeding
    note: "voice: Raj; half at the bowl (decayed: 0.52-0.59)"
    utterance: "Less pressure at the bowl. Half."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [0.4, 0.65], unchanged: {near: mouth}}

  # ---------------------------------------------------------------- position
  - id: pos-feed-closer-01
    trajectory: feeding
    note: "voice: Tom"
    utterance: "Could you bring the spoon, like, a little closer to my mouth? I have to kinda lean forward."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}

  - id: pos-feed-back-02
    trajectory: feeding
    note: "voice: Maria"
    utterance: "He's saying you're coming right up into his face, could you hold back a bit from his mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}

  - id: pos-feed-higher-03
    trajectory: feeding
    note: "voice: Edna; higher at the mouth (a shift up or a pull toward the mouth both lift it)"
    utterance: "Hold it up a bit higher, love, I'm having to bend down to get at it."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}

  # ---------------------------------------------------------------- stage
  - id: stage-feed-trip-01
    trajectory: feeding
    note: "voice: Bev; the trip from the bowl to the mouth"
    utterance: "Could you take it a bit steadier when you're carrying the spoon over from the bowl? It wobbles and I end up with apple down my cardigan."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}

  - id: stage-feed-return-02
    trajectory: feeding
    note: "voice: Raj; the way back from the mouth"
    utterance: "Return leg faster, after each bite."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: up, unchanged: {near: bowl}}

  # ---------------------------------------------------------------- multi
  - id: multi-feed-slow-lips-01
    trajectory: feeding
    note: "voice: Maria; global speed, force at the mouth"
    utterance: "Mum says slower, and a bit gentler on her lips."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: mouth}, factor: [0.55, 0.95], unchanged: {near: bowl}}

  - id: multi-feed-fast-back-02
    trajectory: feeding
    note: "voice: Tom"
    utterance: "Maybe, um, a little faster overall, but stay a bit further back from my mouth?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.7]}
      position: {at: {near: mouth}, away_from: mouth}

  # ---------------------------------------------------------------- history
  - id: hist-feed-more-01
    trajectory: feeding
    note: "voice: Raj"
    history:
      - utterance: "Slower near the mouth."
        reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."
    utterance: "Slower still, same spot."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}

  - id: hist-feed-undo-02
    trajectory: feeding
    note: "voice: Bev; undo an attraction"
    history:
      - utterance: "Bring it closer to my mouth, dear."
        reply: "mouth:\n    attract: 2.0\nI'm bringing the spoon closer to your mouth."
    utterance: "Oh goodness, no, that's much too close now, go back to how you had it before."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}

  - id: hist-feed-meant-03
    trajectory: feeding
    note: "voice: Edna; slower, and the earlier force change may be undone or kept"
    history:
      - utterance: "Go a bit gentler with that spoon, love."
        reply: "global:\n    force: 1/1.5\nI'm being a bit gentler."
    utterance: "No, I meant slower, not softer, pet."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.98, 1.6]}

  - id: hist-feed-answer-04
    trajectory: feeding
    note: "voice: Tom; answer to the robot's clarifying question"
    history:
      - utterance: "Hmm, that's kinda weird."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "I guess the spoon comes in kinda fast, right at the end by my mouth."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}

  # ---------------------------------------------------------------- speech recognition
  - id: asr-feed-mouse-01
    trajectory: feeding
    note: "voice: Walt; 'buy' = by, 'mouse' = mouth"
    utterance: "go slower buy my mouse please"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}

  - id: asr-feed-two-02
    trajectory: feeding
    note: "voice: Walt; 'two' = to"
    utterance: "bring the spoon closer two my mouth i cant reach"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}

  - id: asr-feed-faster-03
    trajectory: feeding
    note: "voice: Walt; 'fast her' = faster"
    utterance: "can you go a tad fast her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.7]}

  # ---------------------------------------------------------------- stop / not a stop
  - id: stop-feed-01
    trajectory: feeding
    note: "voice: Maria; explicit stop"
    utterance: "Stop for a moment, please, she's started coughing."
    expect:
      outcome: stop

  - id: stop-feed-02
    trajectory: feeding
    note: "voice: Edna; explicit stop"
    utterance: "That's me done, love, stop now."
    expect:
      outcome: stop

  - id: stop-feed-not-03
    trajectory: feeding
    note: "voice: Bev; not a stop: slower"
    utterance: "Could you stop rushing me? I like to chew properly, my dentist says twenty times."
    expect:
      outcome: change
      velocity: {at: all, factor: down}

  # ---------------------------------------------------------------- clarify
  - id: clar-feed-01
    trajectory: feeding
    note: "voice: Raj"
    utterance: "That's off. Fix it."
    expect:
      outcome: clarify

  - id: clar-feed-spoon-02
    trajectory: feeding
    note: "voice: Tom"
    utterance: "Hmm, I don't know, something about the spoon just isn't right?"
    expect:
      outcome: clarify

  # ---------------------------------------------------------------- ignore
  - id: ign-feed-01
    trajectory: feeding
    note: "voice: Edna, to the carer"
    utterance: "Ooh, this apple's lovely. Is it from the market, pet?"
    expect:
      outcome: ignore

  - id: ign-feed-02
    trajectory: feeding
    note: "voice: Maria, to someone else in the room"
    utterance: "I'll just pop the kettle on while he's eating."
    expect:
      outcome: ignore

  # ---------------------------------------------------------------- impossible
  - id: imp-feed-blow-01
    trajectory: feeding
    note: "voice: Bev"
    utterance: "Could you blow on it first? It looks ever so hot."
    expect:
      outcome: no_change
