# cases/dev4: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-itch-01
    trajectory: scratching
    utterance: "Can you scratch a bit quicker? It's that slow it's making the itch worse."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: vel-scr-long-02
    trajectory: scratching
    utterance: "Slow, slow, nice long slow scratches, not this frantic back and forth."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-scr-half-03
    trajectory: scratching
    utterance: "Could you do it at about half the speed?"
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - id: frc-scr-nails-04
    trajectory: scratching
    utterance: "Dig in a bit more, go on, I can hardly feel it."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-scr-mad-05
    trajectory: scratching
    utterance: "Much harder than that, really go at it, it's driving me up the wall."
    expect: {outcome: change, force: {at: all, factor: [1.8, 3.0]}}
  - id: pos-scr-elbow-06
    trajectory: scratching
    utterance: "It's more up towards the elbow where it itches, not right on the wrist."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-above-07
    trajectory: scratching
    utterance: "Little bit higher up my arm, just above where you are now."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-bone-08
    trajectory: scratching
    utterance: "Scratch nearer the wrist bone, that's where it's worst."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left wrist}}
  - id: stage-scr-creep-09
    trajectory: scratching
    utterance: "You come in ever so fast at the beginning, could you creep in slower before you start?"
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: {near: left wrist}}}
  - id: stage-scr-dawdle-10
    trajectory: scratching
    utterance: "Going away afterwards you can go quicker, no need to dawdle."
    expect: {outcome: change, velocity: {at: [13, 14], factor: up, unchanged: {near: left wrist}}}
  - id: multi-scr-touch-11
    trajectory: scratching
    utterance: "Move up a bit toward my elbow and ease off the pressure a touch while you're at it."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}, force: {at: all, factor: [0.6, 0.95]}}
  - id: hist-scr-even-12
    trajectory: scratching
    history:
      - utterance: "Scratch a bit harder."
        reply: "global:\n    force: 1.5\nI'm scratching a bit harder."
    utterance: "Ooh yes, more than that even."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: hist-scr-toofar-13
    trajectory: scratching
    history:
      - utterance: "Further up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving further up your arm."
    utterance: "Ooh, too far now, you've gone past it, come back down a little bit."
    expect: {outcome: change, position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], toward: left wrist}}
  - id: hist-scr-raw-14
    trajectory: scratching
    history:
      - utterance: "Hmm, no, not like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Just gentler, it's getting a bit raw."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: asr-scr-hard-15
    trajectory: scratching
    utterance: "can you scratch hard her than that"
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: asr-scr-fastor-16
    trajectory: scratching
    utterance: "go fast or its still itching"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: asr-scr-towards-17
    trajectory: scratching
    utterance: "more to wards my el bow"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: stop-scr-trick-18
    trajectory: scratching
    utterance: "Okay, stop, that's done the trick, thank you."
    expect: {outcome: stop}
  - id: stop-scr-keepgoing-19
    trajectory: scratching
    utterance: "It just won't stop itching, keep going, keep going."
    expect: {outcome: ignore}
  - id: stop-scr-hole-20
    trajectory: scratching
    utterance: "Stop going so fast, you'll wear a hole in me."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: clar-scr-spot-21
    trajectory: scratching
    utterance: "That's not quite the spot."
    expect: {outcome: clarify}
  - id: clar-scr-sortof-22
    trajectory: scratching
    utterance: "Eh, it's sort of... no."
    expect: {outcome: clarify}
  - id: ign-scr-bbq-23
    trajectory: scratching
    utterance: "These mosquito bites are the worst, I got them at my sister's barbecue."
    expect: {outcome: ignore}
  - id: imp-scr-back-24
    trajectory: scratching
    utterance: "Can you do my back next? I can never reach it myself."
    expect: {outcome: no_change}
  - id: imp-scr-calamine-25
    trajectory: scratching
    utterance: "Put some of that calamine lotion on it while you're at it."
    expect: {outcome: no_change}
