# cases/heldout47: held-back set, never tune on it (see README.md)
# Part A: built-in scenario 'scratching'. Voices are named in each case's note.
cases:
  - id: vel-scr-quicker-01
    trajectory: scratching
    note: "voice: Doug, chatty American retiree"
    utterance: "Heck, you can scratch a lot quicker than that, it's like being tickled by a snail."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-scr-slower-02
    trajectory: scratching
    note: "voice: Priya, hedges a lot"
    utterance: "Would it be okay to slow down just slightly? Only if it's no bother."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-scr-half-03
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Cut scratch velocity to fifty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: frc-scr-harder-01
    trajectory: scratching
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Give it a proper good scratch, love, dig in harder, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-lighter-02
    trajectory: scratching
    note: "voice: Maria, carer speaking for the person"
    utterance: "He bruises very easily, so a much lighter touch, please."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-scr-wristbone-03
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Reduce force near the wrist bone."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down}
  - id: pos-scr-up-01
    trajectory: scratching
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Bit further up me arm, love, that's where the itch is."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-elbow-02
    trajectory: scratching
    note: "voice: Doug, chatty American retiree"
    utterance: "Can you scoot on over closer to my elbow? The itch is kinda in that neck of the woods."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-away-03
    trajectory: scratching
    note: "voice: Priya, hedges a lot"
    utterance: "Sorry, um, you're maybe a bit too close to my wrist bone, could you move away from it a little?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-proximal-04
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Move the scratch point proximally, toward the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stage-scr-approach-01
    trajectory: scratching
    note: "voice: Doug, chatty American retiree"
    utterance: "When you're first heading over to me, take it nice and easy, no need to come barrelling in."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-leave-02
    trajectory: scratching
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "When you've done, you can get off a bit sharpish, no need to hang about."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]}
  - id: multi-scr-slowhard-01
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Slower, and press harder."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: up}
  - id: multi-scr-upgentle-02
    trajectory: scratching
    note: "voice: Maria, carer speaking for the person"
    utterance: "He wants it a bit further up toward the elbow, and a little gentler while you're at it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
      force: {at: all, factor: [0.6, 0.95]}
  - id: hist-scr-more-01
    trajectory: scratching
    note: "voice: Edna, 82, Yorkshire dialect"
    history:
      - utterance: "Go further up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving further up toward your elbow."
    utterance: "A bit more yet, love, nearly there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-back-02
    trajectory: scratching
    note: "voice: Maria, carer speaking for the person"
    history:
      - utterance: "She says higher up her arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving up toward her elbow."
    utterance: "Oh, now she says that's too far, come back down a little."
    expect:
      outcome: change
      position: {at: [4, 6, 8, 10, 12], toward: left wrist}
  - id: hist-scr-undo-03
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    history:
      - utterance: "Increase force 50 percent."
        reply: "global:\n    force: 1.5\nI'm pressing 50 percent harder."
    utterance: "Undo last change."
    expect:
      outcome: change
      force: {at: all, factor: [0.62, 0.72]}
  - id: hist-scr-answer-04
    trajectory: scratching
    note: "voice: Priya, hedges a lot"
    history:
      - utterance: "Hmm, that's... I'm not sure about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "I guess, maybe, it's a bit too slow? Sort of?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-scr-up-01
    trajectory: scratching
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "scratch higher up my um arm towards the el bow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-harder-02
    trajectory: scratching
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "just a little bit hard a than that"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-slow-03
    trajectory: scratching
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "slow down its two fast"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: stop-scr-01
    trajectory: scratching
    note: "voice: Maria, carer speaking for the person"
    utterance: "Stop, stop, she's had enough for now."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    note: "voice: Priya, hedges a lot"
    utterance: "Could you, um, stop please? Sorry."
    expect:
      outcome: stop
  - id: stop-scr-not-03
    trajectory: scratching
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Oh, don't stop, love, that's the very spot, keep going."
    expect:
      outcome: no_change
  - id: clar-scr-01
    trajectory: scratching
    note: "voice: Doug, chatty American retiree"
    utterance: "Hmm, nope, that ain't it, that ain't it at all."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    note: "voice: Maria, carer speaking for the person"
    utterance: "She's pulling a face, something's not right for her."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Our Susan's bringing the little one round later."
    expect:
      outcome: ignore
  - id: ign-scr-02
    trajectory: scratching
    note: "voice: Doug, chatty American retiree"
    utterance: "Man, the Cubs were awful last night, weren't they?"
    expect:
      outcome: ignore
  - id: imp-scr-back-01
    trajectory: scratching
    note: "voice: Priya, hedges a lot"
    utterance: "Um, actually, could you maybe scratch my back instead?"
    expect:
      outcome: no_change
