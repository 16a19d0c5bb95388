# cases/heldout20: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-touchslower-01
    trajectory: scratching
    utterance: "Slow your strokes down a touch."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-scr-clappers-02
    trajectory: scratching
    utterance: "Blimey, you're going like the clappers, calm down."
    note: British idiom for very fast
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-scr-threetimes-03
    trajectory: scratching
    utterance: "You can go three times as fast, honestly, I won't break."
    note: x3 meets the 0.1 m/s cap on the 0.04 waypoints (x2.5)
    expect:
      outcome: change
      velocity: {at: all, factor: [2.4, 3.0]}
  - id: frc-scr-cantfeel-01
    trajectory: scratching
    utterance: "Harder, I can't even feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-gentlydoes-02
    trajectory: scratching
    utterance: "Gently does it, that's a bit rough."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-twice-03
    trajectory: scratching
    utterance: "Scratch about twice as hard as that."
    expect:
      outcome: change
      force: {at: all, factor: [1.85, 2.15]}
  - id: pos-scr-nearer-elbow-01
    trajectory: scratching
    utterance: "It's higher up than that, nearer the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-middle-02
    trajectory: scratching
    utterance: "Go further up my arm, the itch is more towards the middle."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-wristbone-03
    trajectory: scratching
    utterance: "You're right on the wrist bone, shift off it a bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: stage-scr-start-slow-01
    trajectory: scratching
    utterance: "Come in nice and slow at the start so I can see where you're going."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-leave-quick-02
    trajectory: scratching
    utterance: "Once you're finished you can get out of the way a bit quicker."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: [1.05, 1.8], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-harder-quicker-01
    trajectory: scratching
    utterance: "Harder, and a little quicker too."
    expect:
      outcome: change
      force: {at: all, factor: up}
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: multi-scr-harder-up-02
    trajectory: scratching
    utterance: "Scratch harder, and go further up towards my elbow."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-further-01
    trajectory: scratching
    history:
      - utterance: "Go further up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving further up your arm."
    utterance: "A little bit further still."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-undo-02
    trajectory: scratching
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Ooh, that's too much, go back to how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.56]}
  - id: hist-scr-answer-03
    trajectory: scratching
    history:
      - utterance: "That's not the spot."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's further up, toward my elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-lessquick-04
    trajectory: scratching
    history:
      - utterance: "Faster, please."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Hmm, not quite that quick."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-scr-hardher-01
    trajectory: scratching
    utterance: "you can scratch hard a than that"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-towards-elbows-02
    trajectory: scratching
    utterance: "go up to wards my elbows"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-torough-03
    trajectory: scratching
    utterance: "ooh its to rough on my skin"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-scr-enough-01
    trajectory: scratching
    utterance: "That'll do, thanks, you can stop now."
    expect:
      outcome: stop
  - id: stop-scr-notstop-samespot-02
    trajectory: scratching
    utterance: "Stop scratching the same spot, move higher up my arm."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-notstop-thespot-03
    trajectory: scratching
    utterance: "Oh don't stop, that's exactly the spot."
    expect:
      outcome: no_change
  - id: clar-scr-notquite-01
    trajectory: scratching
    utterance: "Mm, not quite."
    expect:
      outcome: clarify
  - id: clar-scr-funny-wrist-02
    trajectory: scratching
    utterance: "Ooh, my wrist feels ever so peculiar with that."
    expect:
      outcome: clarify
  - id: ign-scr-cat-01
    trajectory: scratching
    utterance: "The cat's been scratching the sofa again."
    expect:
      outcome: ignore
  - id: ign-scr-allmorning-02
    trajectory: scratching
    utterance: "Ooh, I've had this itch all morning."
    expect:
      outcome: no_change
  - id: imp-scr-back-01
    trajectory: scratching
    utterance: "Can you do my back next? It's itching something awful."
    expect:
      outcome: no_change
  - id: imp-scr-cream-02
    trajectory: scratching
    utterance: "Could you put some cream on it after?"
    expect:
      outcome: no_change
