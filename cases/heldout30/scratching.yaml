# cases/heldout30: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-slightly-01
    trajectory: scratching
    note: "voice: priya"
    utterance: "I don't know, maybe could it be just slightly quicker? If that's alright."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-scr-fartoo-02
    trajectory: scratching
    note: "voice: maria"
    utterance: "He's saying it's far too fast for him."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-scr-fifty-03
    trajectory: scratching
    note: "voice: raj"
    utterance: "Bump the speed up fifty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.45, 1.55]}
  - id: frc-scr-digin-01
    trajectory: scratching
    note: "voice: bob"
    utterance: "Man, you could really dig in harder, it's barely doing anything."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-easeoff-02
    trajectory: scratching
    note: "voice: maria"
    utterance: "She finds that a bit rough, can you ease off the pressure?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-fifty-03
    trajectory: scratching
    note: "voice: raj"
    utterance: "Force to fifty percent."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-scr-uparm-01
    trajectory: scratching
    note: "voice: edna"
    utterance: "Bit further up me arm, love, that's where it itches."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-offset-02
    trajectory: scratching
    note: "voice: raj"
    utterance: "Offset away from the wrist joint slightly."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-elbow-03
    trajectory: scratching
    note: "voice: priya"
    utterance: "Sorry, is it possible to, um, go more toward the elbow? I think the itch is sort of up there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stage-scr-start-01
    trajectory: scratching
    note: "voice: edna"
    utterance: "Come in slower at the beginning, love, you made me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-leave-02
    trajectory: scratching
    note: "voice: bob"
    utterance: "Once you're done scratching you can just zip on out of there faster, no need to dawdle."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-slowfirm-01
    trajectory: scratching
    note: "voice: edna"
    utterance: "Slow down a tad and press a bit harder, love."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-scr-firmup-02
    trajectory: scratching
    note: "voice: priya"
    utterance: "Could it maybe be a bit firmer and, um, a bit higher up my arm as well?"
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: multi-scr-fastshift-03
    trajectory: scratching
    note: "voice: raj"
    utterance: "Faster, and shift toward the elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-backoff-01
    trajectory: scratching
    note: "voice: bob"
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Hmm, no, that's a little too much, back it off some."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.95]}
  - id: hist-scr-further-02
    trajectory: scratching
    note: "voice: edna"
    history:
      - utterance: "A bit further up me arm."
        reply: "left elbow:\n    attract: 1.5\nI'm moving a bit further up your arm."
    utterance: "Further still, love."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-gentler-03
    trajectory: scratching
    note: "voice: maria"
    history:
      - utterance: "Could you be a little gentler with her?"
        reply: "global:\n    force: 1/1.5\nI'm being a little gentler."
    utterance: "A little bit more, she says."
    expect:
      outcome: change
      force: {at: all, factor: [0.5, 0.95]}
  - id: hist-scr-otherway-04
    trajectory: scratching
    note: "voice: edna"
    history:
      - utterance: "Speed up a touch, would you."
        reply: "global:\n    velocity: 1.3\nI'm speeding up a little."
    utterance: "Nay, t'other way, love."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-scr-faster-01
    trajectory: scratching
    note: "voice: gerald"
    utterance: "scratch a bit fast or"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-higher-02
    trajectory: scratching
    note: "voice: gerald"
    utterance: "a little hire up my arm"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-pressure-03
    trajectory: scratching
    note: "voice: gerald"
    utterance: "ease off the presher its two hard"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-scr-minute-01
    trajectory: scratching
    note: "voice: priya"
    utterance: "Sorry, could you please stop? I need a minute."
    expect:
      outcome: stop
  - id: stop-scr-whoa-02
    trajectory: scratching
    note: "voice: bob"
    utterance: "Whoa, whoa, stop! Hang on a sec."
    expect:
      outcome: stop
  - id: stop-scr-dontstop-03
    trajectory: scratching
    note: "voice: edna"
    utterance: "Ooh, don't stop, that's the spot, love."
    expect:
      outcome: no_change
  - id: clar-scr-notit-01
    trajectory: scratching
    note: "voice: raj"
    utterance: "No. That's not it."
    expect:
      outcome: clarify
  - id: clar-scr-weird-02
    trajectory: scratching
    note: "voice: bob"
    utterance: "It's just, I dunno, it feels kinda weird, you know?"
    expect:
      outcome: clarify
  - id: ign-scr-game-01
    trajectory: scratching
    note: "voice: bob"
    utterance: "Did you catch the game last night? Unbelievable."
    expect:
      outcome: ignore
  - id: ign-scr-night-02
    trajectory: scratching
    note: "voice: maria"
    utterance: "He's had a rough night, bless him."
    expect:
      outcome: ignore
  - id: imp-scr-ankle-01
    trajectory: scratching
    note: "voice: priya"
    utterance: "Um, could you maybe do my ankle instead? It's really itchy."
    expect:
      outcome: no_change
