# cases/heldout43: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-two-thirds-01
    trajectory: scratching
    utterance: "Reduce velocity to two thirds."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.62, 0.72]}
  - id: vel-scr-bit-quicker-02
    trajectory: scratching
    utterance: "Ee, a bit quicker, pet, it's like watching paint dry at that pace."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-scr-much-faster-03
    trajectory: scratching
    utterance: "Could you do the scratching much faster for him? He says it's far too slow to help."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: frc-scr-dig-in-01
    trajectory: scratching
    utterance: "Dig in there a little harder, would ya? It's itching like crazy and you're barely touching me."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-lighter-02
    trajectory: scratching
    utterance: "Sorry, I think it might be just a touch too firm? Maybe a tiny bit lighter?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-scr-three-newtons-03
    trajectory: scratching
    utterance: "Fifty percent more force."
    expect:
      outcome: change
      force: {at: all, factor: [1.4, 1.6]}
  - id: pos-scr-up-elbow-01
    trajectory: scratching
    utterance: "Further up, love, up towards me elbow, that's where it itches."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-bruise-02
    trajectory: scratching
    utterance: "She's got a bruise right on the wrist bone, can you keep off that bit?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-closer-wrist-03
    trajectory: scratching
    utterance: "Maybe a little closer in to the wrist itself? You seem to be drifting off it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: pos-scr-proximal-04
    trajectory: scratching
    utterance: "Shift the scratch zone proximally, toward the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stage-scr-approach-01
    trajectory: scratching
    utterance: "When you're coming down toward my arm at the beginning, could you maybe come in a bit more slowly?"
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: {near: left wrist}}
  - id: stage-scr-leave-02
    trajectory: scratching
    utterance: "When you've done, you can nip off a bit sharpish, no need to hang about."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: {near: left wrist}}
  - id: multi-scr-faster-harder-01
    trajectory: scratching
    utterance: "Okay so faster, and push a good bit harder too, it's still itching."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-halve-double-02
    trajectory: scratching
    utterance: "Speed halved, force doubled."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
      force: {at: all, factor: [1.9, 2.1]}
  - id: hist-scr-more-01
    trajectory: scratching
    history:
      - utterance: "Press harder, pet."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Bit more yet, go on, pet."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-scr-undo-02
    trajectory: scratching
    history:
      - utterance: "Could you go faster?"
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Oh, actually, sorry, could we go back to how it was before?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.62]}
  - id: hist-scr-other-way-03
    trajectory: scratching
    history:
      - utterance: "Go on up toward my elbow."
        reply: "left elbow:\n    attract: 2.0\nI'm moving up toward your elbow."
    utterance: "Nah, wrong way, other direction, back down toward the wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: hist-scr-answer-04
    trajectory: scratching
    history:
      - utterance: "He's pulling a face, something's not right for him."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "He says it's too light, he can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-harder-01
    trajectory: scratching
    utterance: "could you scratch a tad hard her i can barely feel it"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-faster-02
    trajectory: scratching
    utterance: "can you go fast her its to slow"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-scr-up-elbow-03
    trajectory: scratching
    utterance: "go further up two words the elbow please"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-enough-01
    trajectory: scratching
    utterance: "Stop, please, she's had enough now."
    expect:
      outcome: stop
  - id: stop-scr-arm-now-02
    trajectory: scratching
    utterance: "Stop the arm. Now."
    expect:
      outcome: stop
  - id: stop-scr-not-stop-03
    trajectory: scratching
    utterance: "Stop faffing about and get on with it, love."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: clar-scr-unsure-01
    trajectory: scratching
    utterance: "Hmm, I'm not sure that's quite... it's just not... I don't know."
    expect:
      outcome: clarify
  - id: clar-scr-wrist-02
    trajectory: scratching
    utterance: "Eh, something about my wrist isn't sitting right with this."
    expect:
      outcome: clarify
  - id: ign-scr-trifle-01
    trajectory: scratching
    utterance: "Our Sandra's bringing a trifle round on Sunday."
    expect:
      outcome: ignore
  - id: ign-scr-camera-02
    trajectory: scratching
    utterance: "Jess, can you check the camera's still recording?"
    expect:
      outcome: ignore
  - id: imp-scr-ankle-01
    trajectory: scratching
    utterance: "While you're at it, could you scratch my ankle? It's been itching all day."
    expect:
      outcome: no_change
