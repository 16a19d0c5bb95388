# cases/heldout39: held-back set, never tune on it (see README.md)
# Part A, built-in scenario "bathing" (wipe the left forearm, wrist to elbow, four strokes).
# Voices: Edna (older Northern English woman), Raj (terse engineer), Maria (carer speaking for
# someone), Bev (chatty), Tom (hedging, American), Walt (speech badly recognised).
# Waypoint groups: approach 1-2; contact 3,4,7,8,11,12,15,16 (wrist 3,7,11,15; elbow 4,8,12,16);
# retreat 17-19.
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-bath-slower-01
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Ooh, steady on love, you're going at it like a train. Slow it down."
    expect:
      outcome: change
      velocity: {at: all, factor: down}

  - id: vel-bath-percent-02
    trajectory: bathing
    note: "voice: Raj"
    utterance: "Up the velocity by twenty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}

  - id: vel-bath-wrist-03
    trajectory: bathing
    note: "voice: Maria; a landmark change decays (0.91 of it at the wrist waypoints)"
    utterance: "She says could you take it a bit slower round her wrist, please."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: [0.5, 0.95], unchanged: {near: left elbow}}

  # ---------------------------------------------------------------- force
  - id: frc-bath-harder-01
    trajectory: bathing
    note: "voice: Bev"
    utterance: "You know, my late husband always said I had skin like leather, so honestly you can give it a proper scrub, press harder, I won't break."
    expect:
      outcome: change
      force: {at: all, factor: up}

  - id: frc-bath-elbow-02
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Not so much pressure on me elbow, love, it's tender today."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}

  - id: frc-bath-third-03
    trajectory: bathing
    note: "voice: Raj; reduce by a third = x2/3"
    utterance: "Reduce contact force by a third."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.72]}

  # ---------------------------------------------------------------- position
  - id: pos-bath-up-01
    trajectory: bathing
    note: "voice: Tom; up the chain past the elbow = toward the shoulder"
    utterance: "Could you kinda go further up my arm, like past the elbow? Toward my shoulder, I guess."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}

  - id: pos-bath-down-02
    trajectory: bathing
    note: "voice: Edna; down the arm toward the wrist"
    utterance: "You're hardly doing me wrist at all, come down nearer the wrist, love."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}

  - id: pos-bath-away-03
    trajectory: bathing
    note: "voice: Maria"
    utterance: "He'd like you to keep further off his wrist, he's had a cannula in there this week."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}

  - id: pos-bath-closer-04
    trajectory: bathing
    note: "voice: Raj"
    utterance: "Stay closer to the elbow. You're drifting off it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}

  # ---------------------------------------------------------------- stage
  - id: stage-bath-leave-01
    trajectory: bathing
    note: "voice: Bev; retreat waypoints after the last stroke"
    utterance: "When you've finished and you're going back to wherever it is you go, you can whizz off a lot quicker, no need to dawdle on my account."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}

  - id: stage-bath-start-02
    trajectory: bathing
    note: "voice: Tom; approach waypoints"
    utterance: "Maybe slow down a bit when you're first coming in toward me? It kinda startles me."
    expect:
      outcome: change
      velocity: {at: [1], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}

  # ---------------------------------------------------------------- multi
  - id: multi-bath-slow-gentle-01
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Slower and a bit gentler, love, you're not sanding a door."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.55, 0.95]}

  - id: multi-bath-fast-wrist-02
    trajectory: bathing
    note: "voice: Raj; global speed, force at the wrist only"
    utterance: "Faster overall. Less force at the wrist."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}

  # ---------------------------------------------------------------- history
  - id: hist-bath-more-01
    trajectory: bathing
    note: "voice: Tom"
    history:
      - utterance: "Could you go slower?"
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Hmm, maybe just a tiny bit slower still?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}

  - id: hist-bath-undo-02
    trajectory: bathing
    note: "voice: Bev; undo of a wrist force increase (a reading of 'far too much' as 1/3 gives 0.39)"
    history:
      - utterance: "Press harder on my wrist."
        reply: "left wrist:\n    force: 2.0\nI'm pressing harder at your wrist."
    utterance: "Oh no, actually, that's far too much, could you put it back the way it was before?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.35, 0.8], unchanged: {near: left elbow}}

  - id: hist-bath-meant-03
    trajectory: bathing
    note: "voice: Maria; the wrist may be restored or left, the elbow must get gentler"
    history:
      - utterance: "She says it's too rough on her wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'm being gentler at her wrist."
    utterance: "Sorry, no, she meant the elbow, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}

  - id: hist-bath-answer-04
    trajectory: bathing
    note: "voice: Edna; answer to the robot's clarifying question"
    history:
      - utterance: "Ooh, I don't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's too heavy-handed, love, press lighter."
    expect:
      outcome: change
      force: {at: all, factor: down}

  # ---------------------------------------------------------------- speech recognition
  - id: asr-bath-slow-risk-01
    trajectory: bathing
    note: "voice: Walt; 'slow or' = slower, 'risk' = wrist"
    utterance: "could you go a bit slow or by my risk"
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: [0.5, 0.95], unchanged: {near: left elbow}}

  - id: asr-bath-hard-elbow-02
    trajectory: bathing
    note: "voice: Walt; 'hard or' = harder, 'el bow' = elbow"
    utterance: "press hard or on the el bow please"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}

  - id: asr-bath-gentle-03
    trajectory: bathing
    note: "voice: Walt; 'jen tell' = gentle"
    utterance: "be more jen tell with the washing"
    expect:
      outcome: change
      force: {at: all, factor: down}

  # ---------------------------------------------------------------- stop / not a stop
  - id: stop-bath-01
    trajectory: bathing
    note: "voice: Edna; explicit stop"
    utterance: "Stop! Stop, love, that's caught me skin."
    expect:
      outcome: stop

  - id: stop-bath-02
    trajectory: bathing
    note: "voice: Raj; explicit stop"
    utterance: "Stop. Halt the arm, now."
    expect:
      outcome: stop

  - id: stop-bath-not-03
    trajectory: bathing
    note: "voice: Bev; not a stop: a force change"
    utterance: "Could you stop scrubbing quite so hard? It's making my arm go all red."
    expect:
      outcome: change
      force: {at: all, factor: down}

  # ---------------------------------------------------------------- clarify
  - id: clar-bath-01
    trajectory: bathing
    note: "voice: Tom"
    utterance: "Hmm. That's... I don't know, that's not quite it."
    expect:
      outcome: clarify

  - id: clar-bath-elbow-02
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Ooh, that feels ever so funny on me elbow."
    expect:
      outcome: clarify

  # ---------------------------------------------------------------- ignore
  - id: ign-bath-01
    trajectory: bathing
    note: "voice: Bev"
    utterance: "Did I tell you my granddaughter's getting married in June? Lovely lad, he's an electrician."
    expect:
      outcome: ignore

  - id: ign-bath-02
    trajectory: bathing
    note: "voice: Maria, talking to the person, not the robot"
    utterance: "Mum, shall I put Countdown on for you after this?"
    expect:
      outcome: ignore

  # ---------------------------------------------------------------- impossible
  - id: imp-bath-water-01
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Can you make the water a bit warmer, love? It's gone cold."
    expect:
      outcome: no_change
