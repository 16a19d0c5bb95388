# cases/heldout41: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-much-faster-01
    trajectory: scratching
    note: "voice: Gary, chatty"
    utterance: "Honestly you can scratch a lot quicker than that, it's like being tickled by a snail."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-scr-slower-02
    trajectory: scratching
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Mum says you're going too fast for her, can you slow it down?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-scr-twenty-pct-03
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Take twenty percent off the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.77, 0.83]}
  - id: frc-scr-harder-01
    trajectory: scratching
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Give it a good dig, love, I can barely feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-tiny-lighter-02
    trajectory: scratching
    note: "voice: Harold, hedges a lot"
    utterance: "Maybe, um, a tiny bit lighter? If that's okay?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.96]}
  - id: frc-scr-way-too-much-03
    trajectory: scratching
    note: "voice: Gary, chatty"
    utterance: "Oof, way too much pressure there mate, you're going to take the skin off."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: pos-scr-up-arm-01
    trajectory: scratching
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "It's further up, pet, up me arm a bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-toward-elbow-02
    trajectory: scratching
    note: "voice: Marisol, carer speaking for the person"
    utterance: "The itch is nearer his elbow, can you move over that way?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-off-wrist-03
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Move off the wrist bone."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-closer-wrist-04
    trajectory: scratching
    note: "voice: Marisol, carer speaking for the person"
    utterance: "He says you keep drifting off, stay closer in on his wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-approach-01
    trajectory: scratching
    note: "voice: Harold, hedges a lot"
    utterance: "When you're, er, coming in toward me at the beginning, that's a little fast for my liking."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: {near: left wrist}}
  - id: stage-scr-retract-02
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Faster on the retract once you've finished scratching."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: {near: left wrist}}
  - id: multi-scr-harder-up-01
    trajectory: scratching
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Harder, pet, and a bit further up towards me elbow."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: multi-scr-slow-gentle-02
    trajectory: scratching
    note: "voice: Gary, chatty"
    utterance: "Slow it right down and be a lot gentler, my skin's all flaky and sore today."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.33, 0.56]}
  - id: multi-scr-quick-light-03
    trajectory: scratching
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Quicker for him, but ease up on the pressure."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: hist-scr-more-up-01
    trajectory: scratching
    note: "voice: Gary, chatty"
    history:
      - utterance: "Could you go further up my arm?"
        reply: "left elbow:\n    attract: 2.0\nI'm moving further up toward your elbow."
    utterance: "Yeah, bit more still, you're nearly there."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], toward: left elbow}
  - id: hist-scr-revert-02
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    history:
      - utterance: "Double the force."
        reply: "global:\n    force: 2.0\nI'm doubling the force."
    utterance: "Revert that last change."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.65]}
  - id: hist-scr-answer-03
    trajectory: scratching
    note: "voice: Harold, hedges a lot"
    history:
      - utterance: "Oh, hmm, that's not quite it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "I suppose, maybe, it's a little slow? Could it go quicker?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-scr-harder-01
    trajectory: scratching
    note: "voice: Walter, badly recognised speech"
    utterance: "scratch hard her i cant hardly feel it"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-up-arm-02
    trajectory: scratching
    note: "voice: Walter, badly recognised speech"
    utterance: "can you go up my on a bit more"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-too-fast-03
    trajectory: scratching
    note: "voice: Walter, badly recognised speech"
    utterance: "its a bit to fast for me"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: stop-scr-01
    trajectory: scratching
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Right, you can stop now, that's done the trick."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Stop. Arm's cramping."
    expect:
      outcome: stop
  - id: stop-scr-not-dont-stop-03
    trajectory: scratching
    note: "voice: Gary, chatty; not a stop"
    utterance: "Oh don't stop, that's the exact spot, that is absolute heaven."
    expect:
      outcome: no_change
  - id: clar-scr-01
    trajectory: scratching
    note: "voice: Marisol, carer speaking for the person"
    utterance: "He's making a face, I don't think he likes that."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    note: "voice: Gary, chatty"
    utterance: "Nah, that isn't really doing much for me, to be honest."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    note: "voice: Harold, hedges a lot"
    utterance: "Sorry, I was just talking to my daughter on the phone."
    expect:
      outcome: ignore
  - id: ign-scr-02
    trajectory: scratching
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "These midges have had a right feast on me this summer."
    expect:
      outcome: ignore
  - id: imp-scr-ankle-01
    trajectory: scratching
    note: "voice: Raj, terse lab engineer"
    utterance: "Scratch the left ankle next."
    expect:
      outcome: no_change
