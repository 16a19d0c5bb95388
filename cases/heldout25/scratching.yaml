# cases/heldout25: held-back set, never tune on it (see README.md)
# Built-in scratching scenario: back and forth just above the left wrist (goal: the upper forearm).
cases:
  # --- velocity -------------------------------------------------------------------------------
  - id: vel-scr-quicker-itchy-01
    trajectory: scratching
    utterance: "Could you scratch a little quicker? It's super itchy."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-scr-way-too-fast-02
    trajectory: scratching
    utterance: "Whoa, that's way too fast, slow it right down."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-scr-a-fifth-03
    trajectory: scratching
    utterance: "Knock the speed down by about a fifth."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.76, 0.84]}

  # --- force ----------------------------------------------------------------------------------
  - id: frc-scr-dig-in-01
    trajectory: scratching
    utterance: "I can hardly feel that, dig your scratcher in a bit more."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-kinda-scraping-02
    trajectory: scratching
    utterance: "That's kinda scraping me, go lighter."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-twice-as-hard-03
    trajectory: scratching
    utterance: "Press twice as hard as you are now."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}

  # --- position -------------------------------------------------------------------------------
  - id: pos-scr-itch-nearer-elbow-01
    trajectory: scratching
    utterance: "It's not there, the itchy bit's more up towards my elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-bony-wrist-02
    trajectory: scratching
    utterance: "Not so close to my wrist bone, it's a bit bony there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}

  # --- stage ----------------------------------------------------------------------------------
  - id: stage-scr-reaching-in-01
    trajectory: scratching
    utterance: "Come in more slowly when you're reaching for my arm."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-moving-off-02
    trajectory: scratching
    utterance: "When you move off afterwards, you can go quicker."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}

  # --- several changes ------------------------------------------------------------------------
  - id: multi-scr-faster-harder-01
    trajectory: scratching
    utterance: "Quicker and harder, this itch is driving me up the wall."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-up-ease-off-02
    trajectory: scratching
    utterance: "Go up towards my elbow and ease off the pressure."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
      force: {at: all, factor: down}
  - id: multi-scr-slower-firmer-03
    trajectory: scratching
    utterance: "Slightly slower, and a touch firmer."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [1.05, 1.6]}

  # --- history --------------------------------------------------------------------------------
  - id: hist-scr-even-more-01
    trajectory: scratching
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Ooh, that's the ticket, give me more of that."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-scr-opposite-02
    trajectory: scratching
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Oops, wrong way, I meant the opposite of that."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-scr-pressure-back-03
    trajectory: scratching
    history:
      - utterance: "A bit lighter, please."
        reply: "global:\n    force: 1/1.5\nI'm pressing a little lighter."
    utterance: "Hmm, no, it was better before, put the pressure back."
    expect:
      outcome: change
      force: {at: all, factor: [1.3, 2.1]}
  - id: hist-scr-answer-further-up-04
    trajectory: scratching
    history:
      - utterance: "Hmm, not like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Just a little further up, towards the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}

  # --- speech-recognition damage --------------------------------------------------------------
  - id: asr-scr-hard-her-01
    trajectory: scratching
    utterance: "scratch it hard her than that"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-to-quick-02
    trajectory: scratching
    utterance: "your moving to quick for my liking"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-scr-clothes-are-03
    trajectory: scratching
    utterance: "move clothes are to my elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}

  # --- stops and things that are not stops ----------------------------------------------------
  - id: stop-scr-enough-01
    trajectory: scratching
    utterance: "Okay stop, that's enough now."
    expect:
      outcome: stop
  - id: stop-scr-ow-02
    trajectory: scratching
    utterance: "Ow! Stop it!"
    expect:
      outcome: stop
  - id: stop-scr-digging-marks-03
    trajectory: scratching
    utterance: "Stop digging in so much, it's leaving marks."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-scr-so-careful-04
    trajectory: scratching
    utterance: "You can stop being so careful, give it a proper scratch."
    expect:
      outcome: change
      force: {at: all, factor: up}

  # --- unclear --------------------------------------------------------------------------------
  - id: clar-scr-bit-odd-01
    trajectory: scratching
    utterance: "That feels a bit odd."
    expect:
      outcome: clarify
  - id: clar-scr-wrist-wrong-02
    trajectory: scratching
    utterance: "My wrist doesn't feel right."
    expect:
      outcome: clarify

  # --- small talk -----------------------------------------------------------------------------
  - id: ign-scr-long-day-01
    trajectory: scratching
    utterance: "Ooh, it's been such a long day."
    expect:
      outcome: ignore
  - id: ign-scr-buses-02
    trajectory: scratching
    utterance: "Our Jim says the buses are on strike again tomorrow."
    expect:
      outcome: no_change

  # --- impossible -----------------------------------------------------------------------------
  - id: imp-scr-back-instead-01
    trajectory: scratching
    utterance: "Could you get the itch on my back instead?"
    expect:
      outcome: no_change
