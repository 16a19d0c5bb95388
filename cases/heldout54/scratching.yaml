# cases/heldout54: held-back set, never tune on it (see README.md)
# part A: built-in scenario 'scratching'; voices are named in each note
cases:
  - id: vel-scr-pace-01
    trajectory: scratching
    note: "voice: Gary"
    utterance: "Boy, this is slow going, you can really pick up the pace there, buddy."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.5, 3.0]}
  - id: vel-scr-touch-02
    trajectory: scratching
    note: "voice: Rosa"
    utterance: "She says it's a little too quick for her, can you slow it down a touch?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-scr-halve-03
    trajectory: scratching
    note: "voice: Dev"
    utterance: "Halve the stroke speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: frc-scr-itch-01
    trajectory: scratching
    note: "voice: Gary"
    utterance: "Dig in harder, I've got an itch like you wouldn't believe."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-rough-02
    trajectory: scratching
    note: "voice: Margaret"
    utterance: "Nay, that's too rough, tha'll have t'skin off me."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-pct-03
    trajectory: scratching
    note: "voice: Dev"
    utterance: "Force up twenty percent."
    expect:
      outcome: change
      force: {at: all, factor: [1.15, 1.25]}
  - id: pos-scr-elbow-01
    trajectory: scratching
    note: "voice: Priya"
    utterance: "I'm sorry, it's actually, um, more up towards my elbow where it itches?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-offbone-02
    trajectory: scratching
    note: "voice: Dev"
    utterance: "Tool's sitting right on the wrist bone. Move off it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-nobbut-03
    trajectory: scratching
    note: "voice: Margaret"
    utterance: "Nobbut a touch further up me arm, love."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-joint-04
    trajectory: scratching
    note: "voice: Rosa"
    utterance: "She wants it right on the wrist joint itself, can you get a bit closer in?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-retreat-01
    trajectory: scratching
    note: "voice: Dev"
    utterance: "Double the retreat speed."
    expect:
      outcome: change
      velocity: {at: [13], factor: [1.8, 2.1], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-comin-02
    trajectory: scratching
    note: "voice: Margaret"
    utterance: "Tek thi time comin' in, I don't like it rushin' at me."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [13, 14]}
  - id: multi-scr-tickle-01
    trajectory: scratching
    note: "voice: Margaret"
    utterance: "Slower, and a bit harder an' all, it's nobbut tickling."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: up}
  - id: multi-scr-hedge-02
    trajectory: scratching
    note: "voice: Priya"
    utterance: "Could you maybe go a bit higher up my arm and, um, perhaps be a little gentler too?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
      force: {at: all, factor: down}
  - id: hist-scr-further-01
    trajectory: scratching
    note: "voice: Gary"
    history:
      - utterance: "Move up toward my elbow."
        reply: "left elbow:\n    attract: 2.0\nI'm moving up toward your elbow."
    utterance: "Yeah, that's the ticket, keep going a bit further up."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], toward: left elbow}
  - id: hist-scr-putback-02
    trajectory: scratching
    note: "voice: Rosa"
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Oh dear, that's too much for her, put it back how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.75]}
  - id: hist-scr-answer-03
    trajectory: scratching
    note: "voice: Priya"
    history:
      - utterance: "Hmm, not quite."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's, um, the itch is higher, nearer my elbow?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-otherway-04
    trajectory: scratching
    note: "voice: Dev"
    history:
      - utterance: "A little slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Nope, wrong direction. The other way round."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-scr-fastor-01
    trajectory: scratching
    note: "voice: Walt"
    utterance: "could you scratch a bit fast or"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-risk-02
    trajectory: scratching
    note: "voice: Walt"
    utterance: "use less pressure on the risk"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-scr-hire-03
    trajectory: scratching
    note: "voice: Walt"
    utterance: "a little hire up my arm please"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-plenty-01
    trajectory: scratching
    note: "voice: Gary"
    utterance: "Okay, okay, stop, that's plenty, my arm's happy."
    expect:
      outcome: stop
  - id: stop-scr-hadenough-02
    trajectory: scratching
    note: "voice: Rosa"
    utterance: "Please stop, she's had enough now."
    expect:
      outcome: stop
  - id: stop-scr-dontstop-03
    trajectory: scratching
    note: "voice: Margaret"
    utterance: "Don't stop, that's the very spot, keep at it."
    expect:
      outcome: no_change
  - id: clar-scr-notreet-01
    trajectory: scratching
    note: "voice: Margaret"
    utterance: "Ooh, nay, that's not reet at all."
    expect:
      outcome: clarify
  - id: clar-scr-pattern-02
    trajectory: scratching
    note: "voice: Dev"
    utterance: "Something's off with the scratch pattern."
    expect:
      outcome: clarify
  - id: ign-scr-tea-01
    trajectory: scratching
    note: "voice: Rosa"
    utterance: "Mum, do you want your tea after this or before?"
    expect:
      outcome: ignore
  - id: ign-scr-phone-02
    trajectory: scratching
    note: "voice: Priya"
    utterance: "Oh, sorry, sorry, that was just my phone buzzing."
    expect:
      outcome: ignore
  - id: imp-scr-blades-01
    trajectory: scratching
    note: "voice: Gary"
    utterance: "While you're at it, could you get that spot between my shoulder blades?"
    expect:
      outcome: no_change
