# cases/dev5: held-back set, never tune on it (see README.md)
# writer A: built-in scratching scenario
cases:
  - id: vel-scr-itch-01
    trajectory: scratching
    utterance: "Can you scratch quicker? It itches like mad."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-scr-eversoslight-02
    trajectory: scratching
    utterance: "Ever so slightly slower, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-scr-twice-03
    trajectory: scratching
    utterance: "Twice as fast, if you can manage it."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: frc-scr-digin-01
    trajectory: scratching
    utterance: "Dig in a bit more, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-sharp-02
    trajectory: scratching
    utterance: "Ow, that thing's sharp, lighter please."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-half-03
    trajectory: scratching
    utterance: "Try about half the pressure."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-scr-nearer-elbow-01
    trajectory: scratching
    utterance: "The itch is higher up, nearer my elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-knobbly-02
    trajectory: scratching
    utterance: "Move off the knobbly bit of my wrist, it's the bone that hurts."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: stage-scr-fright-01
    trajectory: scratching
    utterance: "Come in slower at the beginning, you gave me a fright last time."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-whizz-02
    trajectory: scratching
    utterance: "When you're done you can whizz off as fast as you like."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-spot-01
    trajectory: scratching
    utterance: "A bit harder and a bit faster, that's the spot."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
      force: {at: all, factor: [1.05, 1.8]}
  - id: multi-scr-nails-02
    trajectory: scratching
    utterance: "Slower, but dig your nails in more."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: up}
  - id: hist-scr-smidge-01
    trajectory: scratching
    history:
      - utterance: "Scratch a bit harder."
        reply: "global:\n    force: 1.5\nI'll scratch a bit harder."
    utterance: "Ooh yes, a smidge more than that."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: hist-scr-toofar-02
    trajectory: scratching
    history:
      - utterance: "Go higher up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving up your arm."
    utterance: "Too far, come back down a little."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: hist-scr-answer-03
    trajectory: scratching
    history:
      - utterance: "No, that's not it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "The itch is more over by my elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-hardor-01
    trajectory: scratching
    utterance: "could you scratch a bit hard or"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-hire-02
    trajectory: scratching
    utterance: "scratch hire up my arm"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-thatlldo-01
    trajectory: scratching
    utterance: "Right, stop now, that'll do for today."
    expect:
      outcome: stop
  - id: stop-scr-timid-02
    trajectory: scratching
    utterance: "Stop being so timid with it and give it a proper scratch."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: stop-scr-stay-03
    trajectory: scratching
    utterance: "That's the spot, you can stay right there."
    expect:
      outcome: no_change
  - id: clar-scr-notdoingit-01
    trajectory: scratching
    utterance: "Nah, that's just not doing anything for me, that."
    expect:
      outcome: clarify
  - id: clar-scr-wrist-02
    trajectory: scratching
    utterance: "It's my wrist, it's just, I don't know, it's funny."
    expect:
      outcome: clarify
  - id: ign-scr-powder-01
    trajectory: scratching
    utterance: "I reckon it's the new washing powder that's set me off."
    expect:
      outcome: ignore
  - id: imp-scr-back-01
    trajectory: scratching
    utterance: "Could you do the itchy bit on my back after this?"
    expect:
      outcome: no_change
  - id: imp-scr-cream-02
    trajectory: scratching
    utterance: "Put some of that anti-itch cream on it first, would you?"
    expect:
      outcome: no_change
