# cases/heldout31: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: scratching. Voices: maggie (older northern English), dev (terse
# engineer), joanne (carer speaking for the person), frank (chatty), priya (hedges a lot),
# walt (badly recognised speech).
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-scr-twenty-pct-01
    note: voice=dev
    trajectory: scratching
    utterance: "Increase stroke speed twenty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-scr-allday-02
    note: voice=frank
    trajectory: scratching
    utterance: "Ha, you're scratching like you've got all day, speed it up a bit, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 2.1]}
  - id: vel-scr-fartoofast-03
    note: voice=maggie
    trajectory: scratching
    utterance: "That's far too fast for me, love, slow it right down."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  # ---------------------------------------------------------------- force
  - id: frc-scr-carer-harder-01
    note: voice=joanne
    trajectory: scratching
    utterance: "He says you can scratch harder than that, he can barely feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-tiny-gentler-02
    note: voice=priya
    trajectory: scratching
    utterance: "Could it possibly be a tiny bit gentler? Sorry, it's just a little scratchy."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.96]}
  - id: frc-scr-newtons-03
    note: voice=dev; 2 N now
    trajectory: scratching
    utterance: "Set contact force to three newtons."
    expect:
      outcome: change
      force: {at: all, factor: [1.45, 1.55]}
  # ---------------------------------------------------------------- position
  - id: pos-scr-up-arm-01
    note: voice=frank
    trajectory: scratching
    utterance: "Bit further up my arm, pal, that's where it's really itching."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-away-wristbone-02
    note: voice=joanne
    trajectory: scratching
    utterance: "Her wrist bone's a bit sore, could you keep off it?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-closer-wrist-03
    note: voice=maggie
    trajectory: scratching
    utterance: "Nay, it's right on me wrist, love, come in closer to it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  # ---------------------------------------------------------------- stage
  - id: stage-scr-out-quicker-01
    note: voice=priya
    trajectory: scratching
    utterance: "Maybe you could go a little quicker on the way back out? If that's alright."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-approach-slow-02
    note: voice=dev
    trajectory: scratching
    utterance: "Approach slower. Leave the scratching speed alone."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  # ---------------------------------------------------------------- several changes
  - id: multi-scr-slow-soft-01
    note: voice=maggie
    trajectory: scratching
    utterance: "Slower and softer, love, me skin's gone ever so thin."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-scr-numbers-02
    note: voice=dev
    trajectory: scratching
    utterance: "Speed times one point five, force halved."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.4, 1.6]}
      force: {at: all, factor: [0.45, 0.55]}
  - id: multi-scr-out-harder-03
    note: voice=frank
    trajectory: scratching
    utterance: "Go faster on your way out, and give it a harder scratch while you're at it."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
      force: {at: all, factor: up}
  # ---------------------------------------------------------------- history
  - id: hist-scr-bit-more-force-01
    note: voice=frank
    trajectory: scratching
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Ooh yes, a bit more than that, even."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-scr-put-back-02
    note: voice=maggie
    trajectory: scratching
    history:
      - utterance: "Faster, please."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Hmm, no, put it back how it was, love."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: hist-scr-answer-where-03
    note: voice=priya
    trajectory: scratching
    history:
      - utterance: "That's not really the spot."
        reply: "global:\n    clarification: true\nWhere would you like me to scratch?"
    utterance: "Um, higher up my arm, kind of toward the elbow?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-other-way-04
    note: voice=dev
    trajectory: scratching
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
    utterance: "Wrong direction. Faster."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-scr-harda-01
    note: voice=walt; "give it a harder scratch"
    trajectory: scratching
    utterance: "give it a hard a scratch"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-fasther-02
    note: voice=walt; "a little faster"
    trajectory: scratching
    utterance: "a little fast her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-ruff-risk-03
    note: voice=walt; "not so rough on the wrist"
    trajectory: scratching
    utterance: "not so ruff on the risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down}
  # ---------------------------------------------------------------- stop / not a stop
  - id: stop-scr-thatll-do-01
    note: voice=frank
    trajectory: scratching
    utterance: "Right, that'll do nicely, you can stop now, thanks."
    expect:
      outcome: stop
  - id: stop-scr-stings-02
    note: voice=maggie
    trajectory: scratching
    utterance: "Ow, stop it, stop, that stings!"
    expect:
      outcome: stop
  - id: stop-scr-dont-stop-03
    note: voice=priya; not a stop
    trajectory: scratching
    utterance: "Oh, don't stop yet, it's still a little bit itchy."
    expect:
      outcome: no_change
  # ---------------------------------------------------------------- unclear
  - id: clar-scr-notquite-01
    note: voice=priya
    trajectory: scratching
    utterance: "Hmm, I'm not sure that's quite... right?"
    expect:
      outcome: clarify
  - id: clar-scr-notdoingit-02
    note: voice=frank
    trajectory: scratching
    utterance: "Nah, that's not doing it for me, mate."
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- small talk
  - id: ign-scr-sheila-rash-01
    note: voice=maggie
    trajectory: scratching
    utterance: "Our Sheila had the same rash, you know, she swore by calamine lotion."
    expect:
      outcome: ignore
  - id: ign-scr-logrun-02
    note: voice=dev, to a colleague
    trajectory: scratching
    utterance: "Sam, log this run, I'll look at the traces after lunch."
    expect:
      outcome: no_change
  # ---------------------------------------------------------------- impossible
  - id: imp-scr-neck-01
    note: voice=joanne; the neck is not in the scene
    trajectory: scratching
    utterance: "Could you do the back of his neck next? It's been itching all morning."
    expect:
      outcome: no_change
