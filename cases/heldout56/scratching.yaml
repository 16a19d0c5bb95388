# cases/heldout56: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-welly-01
    trajectory: scratching
    note: "voice: bev"
    utterance: "Ooh, you can go at it a lot quicker than that, it's properly itching, give it some welly!"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-scr-third-02
    trajectory: scratching
    note: "voice: ravi"
    utterance: "Drop the speed by a third."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.72]}
  - id: vel-scr-quick-03
    trajectory: scratching
    note: "voice: carol"
    utterance: "Dad says it's going a bit too quick for him."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: frc-scr-grease-01
    trajectory: scratching
    note: "voice: edna"
    utterance: "Put a bit more elbow grease into it, love, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-lighter-02
    trajectory: scratching
    note: "voice: tom"
    utterance: "I think, um, maybe it's scratching a little bit hard? Perhaps lighter, if that's okay?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-scr-fifty-03
    trajectory: scratching
    note: "voice: ravi"
    utterance: "Force up fifty percent."
    expect:
      outcome: change
      force: {at: all, factor: [1.45, 1.55]}
  - id: pos-scr-up-01
    trajectory: scratching
    note: "voice: edna"
    utterance: "It's higher up where it itches, love, up towards me elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-away-02
    trajectory: scratching
    note: "voice: carol"
    utterance: "Can you move it away from his wrist a bit? The skin's broken just there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-knobbly-03
    trajectory: scratching
    note: "voice: bev"
    utterance: "It's actually right on the knobbly bit of my wrist that's itchy, can you get closer in on that?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-start-01
    trajectory: scratching
    note: "voice: tom"
    utterance: "Could you come in a little slower at the start? It sort of makes me flinch when it comes at me."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-retract-02
    trajectory: scratching
    note: "voice: ravi"
    utterance: "After the final stroke, pull back out at double speed."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: [1.9, 2.1], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-wee-01
    trajectory: scratching
    note: "voice: bev"
    utterance: "Right, that's a bit better, but could you go a touch faster and press a wee bit firmer as well?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-scr-slowup-02
    trajectory: scratching
    note: "voice: carol"
    utterance: "She'd like it slower, and higher up her arm, nearer the elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-nearly-01
    trajectory: scratching
    note: "voice: edna"
    history:
      - utterance: "Move further up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving further up your arm."
    utterance: "Bit more, love, nearly there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-revert-02
    trajectory: scratching
    note: "voice: ravi"
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Scrap that last change, put it back."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: hist-scr-takeback-03
    trajectory: scratching
    note: "voice: tom"
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Oh, hmm, that's maybe a bit much now, could you take it back a little?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-scr-answer-04
    trajectory: scratching
    note: "voice: carol"
    history:
      - utterance: "That's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "He says it's the wrong spot, it's more up towards his elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-hardher-01
    trajectory: scratching
    note: "voice: luis"
    utterance: "press hard her please i can't feel it"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-elbows-02
    trajectory: scratching
    note: "voice: luis"
    utterance: "scratch higher up to wards my elbows"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-slowher-03
    trajectory: scratching
    note: "voice: luis"
    utterance: "just a tad slow or if you can"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-scr-twohard-04
    trajectory: scratching
    note: "voice: luis"
    utterance: "ow that's two hard on my risk"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-scr-phone-01
    trajectory: scratching
    note: "voice: bev"
    utterance: "Oh hang on, hang on, stop a minute, that's my phone going."
    expect:
      outcome: stop
  - id: stop-scr-now-02
    trajectory: scratching
    note: "voice: ravi"
    utterance: "Hold up, stop the whole thing."
    expect:
      outcome: stop
  - id: stop-scr-notstop-03
    trajectory: scratching
    note: "voice: edna"
    utterance: "Ooh, don't stop, love, that's the very spot."
    expect:
      outcome: no_change
  - id: clar-scr-dunno-01
    trajectory: scratching
    note: "voice: tom"
    utterance: "Hmm, I don't know, it's not quite... I don't know."
    expect:
      outcome: clarify
  - id: clar-scr-nope-02
    trajectory: scratching
    note: "voice: ravi"
    utterance: "Nope, that's not the behavior I'm after."
    expect:
      outcome: clarify
  - id: ign-scr-midges-01
    trajectory: scratching
    note: "voice: edna"
    utterance: "Them midges had a right feast on me this summer."
    expect:
      outcome: ignore
  - id: ign-scr-mum-02
    trajectory: scratching
    note: "voice: carol"
    utterance: "You're doing really well, Mum, nearly done now."
    expect:
      outcome: ignore
  - id: imp-scr-back-01
    trajectory: scratching
    note: "voice: bev"
    utterance: "While you're at it, could you give my back a good scratch? It's been driving me mad."
    expect:
      outcome: no_change
