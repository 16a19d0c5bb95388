# cases/heldout24: held-back set, never tune on it (see README.md)

cases:
  - id: vel-scr-quicker-01
    trajectory: scratching
    utterance: "Quicker strokes, please, it's driving me mad."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: up}
  - id: vel-scr-clappers-02
    trajectory: scratching
    utterance: "Whoa, slow down a touch, you're going like the clappers."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-scr-way-03
    trajectory: scratching
    utterance: "You could go way faster than this, honestly, it's barely moving."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: frc-scr-dig-01
    trajectory: scratching
    utterance: "I can hardly feel that. Can you dig in a bit more?"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-ow-02
    trajectory: scratching
    utterance: "Ow, not so hard, you'll break the skin!"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-lot-03
    trajectory: scratching
    utterance: "That needs to be a lot firmer to do any good."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: pos-scr-itch-01
    trajectory: scratching
    utterance: "The itch is further up my arm, nearer the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-hand-02
    trajectory: scratching
    utterance: "Go up my arm a little bit, you're too near my hand."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-bone-03
    trajectory: scratching
    utterance: "Not right on the wrist bone, please, it's too bony there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: stage-scr-coming-01
    trajectory: scratching
    utterance: "Don't rush at my arm like that when you're coming in."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: {near: left wrist}}
  - id: stage-scr-out-02
    trajectory: scratching
    utterance: "Once you're done you can zip back out a bit quicker."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: {near: left wrist}}
  - id: multi-scr-01
    trajectory: scratching
    utterance: "Harder and faster, it's really itching now."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-02
    trajectory: scratching
    utterance: "Slow down and move up towards my elbow a bit."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: multi-scr-03
    trajectory: scratching
    utterance: "Ease off the pressure a little and go a tad faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: all, factor: [0.6, 0.95]}
  - id: hist-scr-evenmore-01
    trajectory: scratching
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Ooh, that's lovely, go on, even more of that."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-scr-scrap-02
    trajectory: scratching
    history:
      - utterance: "Could you go a bit slower?"
        reply: "global:\n    velocity: 1/1.5\nI'll go a little slower."
    utterance: "Actually no, scrap that, I preferred it the way it was before."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.3, 1.7]}
  - id: hist-scr-answer-03
    trajectory: scratching
    history:
      - utterance: "Hmm, that's not quite it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's higher up, near my elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-otherway-04
    trajectory: scratching
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'll press a little harder."
    utterance: "No, other way round, love."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-scr-hard-01
    trajectory: scratching
    utterance: "can you scratch it a bit hard her there"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-hire-02
    trajectory: scratching
    utterance: "hire up my arm please nearer the elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-sure-03
    trajectory: scratching
    utterance: "not sure hard your hurting me"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-scr-01
    trajectory: scratching
    utterance: "Stop, stop, that'll do now, thank you."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    utterance: "Stop it please, my arm's getting sore."
    expect:
      outcome: stop
  - id: stop-scr-notstop-03
    trajectory: scratching
    utterance: "Stop going so fast, it's making me nervous."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-scr-01
    trajectory: scratching
    utterance: "Hmm, that's not really doing it for me."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    utterance: "Eh, my wrist feels a bit strange with that."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    utterance: "These midge bites are the worst, I got them out in the garden."
    expect:
      outcome: no_change
  - id: ign-scr-02
    trajectory: scratching
    utterance: "I'll just pop the kettle on while it does that, Dad."
    expect:
      outcome: ignore
  - id: imp-scr-01
    trajectory: scratching
    utterance: "Could you get the itchy bit on my back as well?"
    expect:
      outcome: no_change
