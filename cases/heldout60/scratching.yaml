# cases/heldout60: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-plus20-01
    trajectory: scratching
    note: "voice: Marcus"
    utterance: "Bump velocity twenty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-scr-snail-02
    trajectory: scratching
    note: "voice: Bev"
    utterance: "You're going at a snail's pace, honey, speed it up."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-scr-smidge-03
    trajectory: scratching
    note: "voice: Oliver"
    utterance: "I think, maybe, it could go just a smidge slower? Only if it's no trouble."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: frc-scr-proper-01
    trajectory: scratching
    note: "voice: Aggie"
    utterance: "Gie it a proper good scratch, hen, much harder than that."
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: [1.8, 3.0]}
  - id: frc-scr-mum-02
    trajectory: scratching
    note: "voice: Lorna"
    utterance: "Mum says it's a bit too rough, could you ease off the pressure slightly?"
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: [0.6, 0.95]}
  - id: frc-scr-onehalf-03
    trajectory: scratching
    note: "voice: Marcus"
    utterance: "Force: one and a half times current."
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: [1.45, 1.55]}
  - id: frc-scr-digin-04
    trajectory: scratching
    note: "voice: Bev"
    utterance: "Oh, that's the spot, just dig in a little more right there on the wrist."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: up}
  - id: pos-scr-upward-01
    trajectory: scratching
    note: "voice: Oliver"
    utterance: "Could you perhaps move a little further up my arm? The itch is more toward the elbow, I think."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-bone-02
    trajectory: scratching
    note: "voice: Aggie"
    utterance: "Ye're right on the wrist bone, move aff it a wee bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-joint-03
    trajectory: scratching
    note: "voice: Bev"
    utterance: "Nope, lower, right down on the wrist joint itself, that's where it itches."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-pullaway-01
    trajectory: scratching
    note: "voice: Lorna"
    utterance: "When you're done and pulling away, you can go quicker, Dad doesn't mind that part."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-approach-02
    trajectory: scratching
    note: "voice: Marcus"
    utterance: "Approach slower. Contact speed unchanged."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-itchin-01
    trajectory: scratching
    note: "voice: Aggie"
    utterance: "Harder and quicker, the baith o' them, it's still itchin'."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: up}
  - id: multi-scr-lighter-02
    trajectory: scratching
    note: "voice: Oliver"
    utterance: "Perhaps a little lighter, and, um, a bit slower too, if that's alright?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: [0.6, 0.95]}
  - id: hist-scr-hair-01
    trajectory: scratching
    note: "voice: Bev"
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Ooh, okay, maybe dial that back just a hair."
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: [0.5, 0.95]}
  - id: hist-scr-otherway-02
    trajectory: scratching
    note: "voice: Marcus"
    history:
      - utterance: "Increase speed."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Negative. Opposite direction on that."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-scr-answer-03
    trajectory: scratching
    note: "voice: Lorna"
    history:
      - utterance: "She says it's not quite right."
        reply: "global:\n    clarification: true\nWhat would she like me to change?"
    utterance: "Higher, she says, towards the elbow end."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-hardher-01
    trajectory: scratching
    note: "voice: ASR"
    utterance: "scratch hard her please its still itchy"
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: up}
  - id: asr-scr-twofast-02
    trajectory: scratching
    note: "voice: ASR"
    utterance: "your going two fast"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-scr-harm-03
    trajectory: scratching
    note: "voice: ASR"
    utterance: "move up my harm a bit"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-gentleor-04
    trajectory: scratching
    note: "voice: ASR"
    utterance: "little bit gentle or on the scratching please"
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: [0.6, 0.95]}
  - id: stop-scr-now-01
    trajectory: scratching
    note: "voice: Marcus"
    utterance: "Stop the arm. Immediately."
    expect:
      outcome: stop
  - id: stop-scr-numb-02
    trajectory: scratching
    note: "voice: Aggie"
    utterance: "Och, stop it the noo, ma arm's gone aw numb."
    expect:
      outcome: stop
  - id: stop-scr-dawdling-03
    trajectory: scratching
    note: "voice: Bev"
    utterance: "You can stop dawdling, honey, hurry it along."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: clar-scr-notquite-01
    trajectory: scratching
    note: "voice: Oliver"
    utterance: "Hmm. I'm not sure that's quite... no. Not quite."
    expect:
      outcome: clarify
  - id: clar-scr-funny-02
    trajectory: scratching
    note: "voice: Aggie"
    utterance: "It's gey funny feelin' on ma wrist."
    expect:
      outcome: clarify
  - id: ign-scr-tea-01
    trajectory: scratching
    note: "voice: Lorna"
    utterance: "Dad, shall I put the kettle on once this is finished?"
    expect:
      outcome: ignore
  - id: ign-scr-battery-02
    trajectory: scratching
    note: "voice: Marcus"
    utterance: "Battery indicator's green. Good."
    expect:
      outcome: no_change
  - id: imp-scr-ankle-01
    trajectory: scratching
    note: "voice: Bev"
    utterance: "When you're finished there, could you get my left ankle? It's been itching all day."
    expect:
      outcome: no_change
