# cases/heldout46: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-faster-01
    trajectory: scratching
    utterance: "Come on, pick up the pace a little, you're scratching slower than molasses in January."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-scr-third-02
    trajectory: scratching
    utterance: "Cut the speed to a third."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.3, 0.37]}
  - id: vel-scr-touch-03
    trajectory: scratching
    utterance: "Nobbut a touch slower, love, it's going a bit sharpish."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: frc-scr-harder-01
    trajectory: scratching
    utterance: "Dig in there, really put some elbow grease into it, it's itching like crazy."
    expect:
      outcome: change
      force: {at: all, factor: [1.5, 3.0]}
  - id: frc-scr-lighter-02
    trajectory: scratching
    utterance: "Maybe... slightly less pressure? It's kind of, I don't know, a bit much."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-scr-firmer-03
    trajectory: scratching
    utterance: "Mum says you're barely touching her, she wants it a lot firmer."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-scr-wrist-04
    trajectory: scratching
    utterance: "Force at the wrist: reduce by a quarter."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.7, 0.88]}
  - id: pos-scr-up-01
    trajectory: scratching
    utterance: "Nay, it's higher up than that where it's itching, love, more up towards me elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-away-02
    trajectory: scratching
    utterance: "Ya know, you're right on the wrist bone there, scoot away from it a smidge."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-toward-03
    trajectory: scratching
    utterance: "Could you, um, possibly stay a bit closer to my wrist? Sorry, I'm not sure if that's clear."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-approach-01
    trajectory: scratching
    utterance: "Approach phase: slow it down. Leave the scratching speed alone."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-retreat-02
    trajectory: scratching
    utterance: "When you're pulling away from her arm afterwards, do it slower, it startles her."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-01
    trajectory: scratching
    utterance: "Go quicker and press harder, both of 'em, it's barely doing a thing."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-02
    trajectory: scratching
    utterance: "Half speed on the way in; force up twenty percent."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.45, 0.55], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
      force: {at: all, factor: [1.15, 1.25]}
  - id: hist-scr-more-01
    trajectory: scratching
    history:
      - utterance: "Scratch a bit harder, love."
        reply: "global:\n    force: 1.5\nI'm scratching a little harder."
    utterance: "Bit more than that, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 2.0]}
  - id: hist-scr-otherway-02
    trajectory: scratching
    history:
      - utterance: "Could you move away from my wrist a bit?"
        reply: "left wrist:\n    attract: 1/1.5\nI'm moving a little away from your wrist."
    utterance: "Oh, um, no, sorry, I think the other way round would be better?"
    expect:
      outcome: change
      position: {at: {closest: left wrist, count: 10}, toward: left wrist}
  - id: hist-scr-between-03
    trajectory: scratching
    history:
      - utterance: "Slow it down, pal."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
    utterance: "Eh, now it's too slow, split the difference, would ya?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.1, 1.9]}
  - id: hist-scr-answer-04
    trajectory: scratching
    history:
      - utterance: "She's not happy with that."
        reply: "global:\n    clarification: true\nWhat would she like me to change?"
    utterance: "She says it just wants to be a little quicker, that's all."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-01
    trajectory: scratching
    utterance: "scratch hard or please it still itches"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-02
    trajectory: scratching
    utterance: "go a little slow or it's to fast"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-scr-03
    trajectory: scratching
    utterance: "move up to wards my elbow please"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-01
    trajectory: scratching
    utterance: "Stop motion, immediately."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    utterance: "Um, sorry, could you please stop? I think I need a little break."
    expect:
      outcome: stop
  - id: stop-scr-notstop-03
    trajectory: scratching
    utterance: "Don't stop, love, that's grand, keep going just like that."
    expect:
      outcome: no_change
  - id: clar-scr-01
    trajectory: scratching
    utterance: "Hmm, nah, that ain't it."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    utterance: "She's pulling a face, something's not right around her wrist."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    utterance: "Our Sandra's coming round later wi' the grandkids."
    expect:
      outcome: ignore
  - id: ign-scr-02
    trajectory: scratching
    utterance: "Sam, can you log the force readings for this run when it's finished?"
    expect:
      outcome: no_change
  - id: imp-scr-01
    trajectory: scratching
    utterance: "Can you scratch my ankle instead? That's where it's really itching."
    expect:
      outcome: no_change
