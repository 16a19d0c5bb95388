# cases/heldout52: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-lotfaster-01
    note: "voice: gloria"
    trajectory: scratching
    utterance: "Oh, you can go back and forth a lot faster than that, sweetie, it's barely doing anything."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-scr-halve-02
    note: "voice: raj"
    trajectory: scratching
    utterance: "Cut the stroke speed in half."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.47, 0.53]}
  - id: vel-scr-clappers-03
    note: "voice: edna"
    trajectory: scratching
    utterance: "Slow it down, love, tha's going like the clappers."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-scr-smidge-04
    note: "voice: neil"
    trajectory: scratching
    utterance: "I think, maybe, it could be a smidge quicker? Only if that's possible."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: frc-scr-harder-01
    note: "voice: mel"
    trajectory: scratching
    utterance: "Dad says can you scratch harder, he can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-percent-02
    note: "voice: raj"
    trajectory: scratching
    utterance: "Drop the force twenty-five percent."
    expect:
      outcome: change
      force: {at: all, factor: [0.72, 0.78]}
  - id: frc-scr-teeny-03
    note: "voice: gloria"
    trajectory: scratching
    utterance: "Just a teeny bit softer, hon, it's a tad scratchy."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: pos-scr-higherarm-01
    note: "voice: gloria"
    trajectory: scratching
    utterance: "Higher up my arm, hon, that's where the itch is."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-offbone-02
    note: "voice: edna"
    trajectory: scratching
    utterance: "Nay, not on t'wrist bone, shift off it a bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-lowerdown-03
    note: "voice: neil"
    trajectory: scratching
    utterance: "Um, it's actually a bit lower down, sort of right on the wrist itself, if that makes sense?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-comein-01
    note: "voice: mel"
    trajectory: scratching
    utterance: "She gets nervous when you come in, could you come in slower?"
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-retract-02
    note: "voice: raj"
    trajectory: scratching
    utterance: "Retract faster once the scratching is done."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-harderquicker-01
    note: "voice: edna"
    trajectory: scratching
    utterance: "Harder and quicker, love, it's right itchy."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-upgentle-02
    note: "voice: neil"
    trajectory: scratching
    utterance: "Could you maybe move a bit further up toward my elbow, and, um, a little more gently too?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-evenharder-01
    note: "voice: gloria"
    trajectory: scratching
    history:
      - utterance: "Scratch a bit harder, would you?"
        reply: "global:\n    force: 1.5\nI'm scratching a bit harder."
    utterance: "Mmm, even harder than that."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-scr-more-02
    note: "voice: raj"
    trajectory: scratching
    history:
      - utterance: "Move up the arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving further up your arm."
    utterance: "Again, same amount."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-goback-03
    note: "voice: mel"
    trajectory: scratching
    history:
      - utterance: "Can you slow down for him?"
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Sorry, that's far too slow now, he says go back to how it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.7, 2.3]}
  - id: hist-scr-answer-04
    note: "voice: neil"
    trajectory: scratching
    history:
      - utterance: "Hmm, that's not really doing it for me."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Oh, er, I suppose a bit firmer would be nice?"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-hire-01
    note: "voice: okafor"
    trajectory: scratching
    utterance: "scratch hire up my arm please"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-rest-02
    note: "voice: okafor"
    trajectory: scratching
    utterance: "not so rough on the rest"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-scr-fastor-03
    note: "voice: okafor"
    trajectory: scratching
    utterance: "scratch a bit fast or than that please"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.7]}
  - id: stop-scr-itchgone-01
    note: "voice: gloria"
    trajectory: scratching
    utterance: "Okay, that's heavenly, you can stop now, the itch is gone."
    expect:
      outcome: stop
  - id: stop-scr-skin-02
    note: "voice: edna"
    trajectory: scratching
    utterance: "Stop, stop! That's catching me skin."
    expect:
      outcome: stop
  - id: stop-scr-notastop-03
    note: "voice: neil"
    trajectory: scratching
    utterance: "Could you, um, stop going quite so fast? Sorry."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-scr-notwhere-01
    note: "voice: gloria"
    trajectory: scratching
    utterance: "Hmm, no, that isn't doing what I hoped, dear."
    expect:
      outcome: clarify
  - id: clar-scr-funny-02
    note: "voice: edna"
    trajectory: scratching
    utterance: "Ooh, that feels funny on me wrist."
    expect:
      outcome: clarify
  - id: ign-scr-coffee-01
    note: "voice: raj"
    trajectory: scratching
    utterance: "Can someone grab me a coffee after this run?"
    expect:
      outcome: ignore
  - id: ign-scr-telly-02
    note: "voice: mel"
    trajectory: scratching
    utterance: "Dad, shall I put the kettle on when this is done?"
    expect:
      outcome: ignore
  - id: imp-scr-ankle-01
    note: "voice: gloria"
    trajectory: scratching
    utterance: "While you're at it, could you scratch my ankle too? It's been itching all morning."
    expect:
      outcome: no_change
