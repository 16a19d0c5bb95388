# cases/heldout51: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: feeding (bowl -> mouth, three trips).
# Waypoints: start 1-2; bowl 3-4, 10-11, 17-18; lift 5, 12, 19; carry to the mouth 6, 13, 20;
# mouth 7, 14, 21; back toward the bowl 8-9, 15-16; back home 22-23.
# Voices (notes): Edna (older Yorkshire woman), Raj (terse lab engineer), Carol (carer speaking
# for her mother / client), Tommy (chatty American retiree), Priya (hedges a lot),
# Glen (speech badly recognised; the transcript is what the recogniser produced).
cases:
  # ---- velocity ------------------------------------------------------------------------------
  - id: vel-feed-faster-01
    note: Tommy
    trajectory: feeding
    utterance: "I'll be ninety by the time I get this soup, can we hurry it along a little?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-slower-02
    note: Carol
    trajectory: feeding
    utterance: "Slow it right down for him, he's struggling to keep up."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-feed-percent-03
    note: Raj
    trajectory: feeding
    utterance: "Reduce feed velocity by 25 percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.72, 0.78]}

  # ---- force ---------------------------------------------------------------------------------
  - id: frc-feed-lip-01
    note: "Priya (lip: at the mouth)"
    trajectory: feeding
    utterance: "The spoon kind of presses on my lip a bit too much, maybe? Could it be lighter?"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    note: Raj
    trajectory: feeding
    utterance: "Increase scoop force at the bowl by 50 percent."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.3, 1.6], unchanged: {near: mouth}}
  - id: frc-feed-bowl-03
    note: Edna (bowl named; a global reading is also fine)
    trajectory: feeding
    utterance: "You're scraping that bowl like you're cross with it. Gentler, love."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down}

  # ---- position ------------------------------------------------------------------------------
  - id: pos-feed-closer-mouth-01
    note: Tommy
    trajectory: feeding
    utterance: "I gotta lean way forward to get at it, bring the spoon closer to my mouth, pal."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-away-face-02
    note: "Carol (face: the mouth)"
    trajectory: feeding
    utterance: "You're coming a bit close to her face, hold it back a touch."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    note: "Edna (directional: up)"
    trajectory: feeding
    utterance: "Hold the spoon up a bit higher when it gets to me, I'm having to duck me head down to it."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: pos-feed-deeper-04
    note: "Priya (attract the bowl or shift down: both pass)"
    trajectory: feeding
    utterance: "I think maybe it's not quite getting to the bottom of the bowl? Could it go a little deeper?"
    expect:
      outcome: change
      position: {at: {near: bowl}, toward: bowl}

  # ---- stage ---------------------------------------------------------------------------------
  - id: stage-feed-carry-01
    note: Carol (the trip to the mouth)
    trajectory: feeding
    utterance: "Can you take it slower while you're bringing the spoon up to him? It's slopping over."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-return-02
    note: Raj (the way back to the bowl)
    trajectory: feeding
    utterance: "Return stroke to the bowl can be faster. Say 1.5 times."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: [1.4, 1.6], unchanged: {near: mouth}}

  # ---- multi ---------------------------------------------------------------------------------
  - id: multi-feed-01
    note: Tommy (global speed + force at the mouth)
    trajectory: feeding
    utterance: "Go a little faster in general, but don't push the spoon so hard against my lips."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-02
    note: Edna (slower, global or at the mouth; closer to the mouth)
    trajectory: feeding
    utterance: "Slow down, love, and bring it a bit closer to me mouth, I can't reach."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down}
      position: {at: {near: mouth}, toward: mouth}

  # ---- history -------------------------------------------------------------------------------
  - id: hist-feed-more-01
    note: Priya
    trajectory: feeding
    history:
      - utterance: "Could you go a little slower, maybe?"
        reply: "global:\n    velocity: 1/1.3\nI'm going a little slower."
    utterance: "Mm, maybe just a little more?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-feed-undo-02
    note: Edna (undo a position change)
    trajectory: feeding
    history:
      - utterance: "Bring it nearer me mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Nay, put it back how it was, that's too close."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-03
    note: Carol (answer to a clarifying question)
    trajectory: feeding
    history:
      - utterance: "He's not happy with that."
        reply: "global:\n    clarification: true\nWhat would he like me to change?"
    utterance: "He says it's all just too quick for him."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-feed-meant-04
    note: Raj (correction of the landmark)
    trajectory: feeding
    history:
      - utterance: "Reduce force at the bowl."
        reply: "bowl:\n    force: 1/2.0\nI'm using less force at the bowl."
    utterance: "Correction: mouth, not bowl."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down}

  # ---- speech recognition --------------------------------------------------------------------
  - id: asr-feed-slower-01
    note: Glen ("can you go slower with the spoon")
    trajectory: feeding
    utterance: "can you go slow her with the spoon"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-feed-away-02
    note: Glen ("not so close to my mouth")
    trajectory: feeding
    utterance: "not so clothes to my mouth"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-bowl-03
    note: Glen ("you're using too much force in the bowl")
    trajectory: feeding
    utterance: "your using to much forcing the bowl"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down}

  # ---- stop ----------------------------------------------------------------------------------
  - id: stop-feed-01
    note: Edna
    trajectory: feeding
    utterance: "Stop, stop, I've still got a mouthful!"
    expect:
      outcome: stop
  - id: stop-feed-02
    note: Tommy
    trajectory: feeding
    utterance: "Hold your horses, stop, I need to cough."
    expect:
      outcome: stop
  - id: stop-feed-not-03
    note: "Edna (not a stop: faster)"
    trajectory: feeding
    utterance: "Stop dawdling with that spoon, I'm starving."
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  # ---- clarify -------------------------------------------------------------------------------
  - id: clar-feed-01
    note: Carol
    trajectory: feeding
    utterance: "Hmm, she's wrinkling her nose at it, something's not right for her."
    expect:
      outcome: clarify
  - id: clar-feed-02
    note: Raj
    trajectory: feeding
    utterance: "That last pass was off."
    expect:
      outcome: clarify

  # ---- ignore --------------------------------------------------------------------------------
  - id: ign-feed-01
    note: Tommy
    trajectory: feeding
    utterance: "This applesauce is the best thing I've had all week."
    expect:
      outcome: ignore
  - id: ign-feed-02
    note: Priya (asking back is also fine)
    trajectory: feeding
    utterance: "Sorry, I'm just a little tired today."
    expect:
      outcome: no_change

  # ---- impossible ----------------------------------------------------------------------------
  - id: imp-feed-01
    note: Edna (no temperature control)
    trajectory: feeding
    utterance: "Could you warm this porridge up a bit, it's gone cold."
    expect:
      outcome: no_change
