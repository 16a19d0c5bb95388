# cases/heldout55: held-back set, never tune on it (see README.md)
# Built-in scenario: scratching. Voices are noted per case.
cases:
  - id: vel-scr-faster-01
    trajectory: scratching
    note: "voice: Gus"
    utterance: "You could scratch a bit quicker than that, y'know, it's not gonna break me."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: vel-scr-slower-02
    trajectory: scratching
    note: "voice: Helen"
    utterance: "Would it be alright to slow down just slightly? It's sort of making me a bit dizzy watching it."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: vel-scr-faster-pct-03
    trajectory: scratching
    note: "voice: Raj"
    utterance: "Scratching speed up fifty percent."
    expect: {outcome: change, velocity: {at: all, factor: [1.45, 1.55]}}
  - id: frc-scr-harder-01
    trajectory: scratching
    note: "voice: Edna"
    utterance: "Eh love, that's nobbut tickling, dig in a bit harder."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-scr-much-lighter-02
    trajectory: scratching
    note: "voice: Claire"
    utterance: "He's saying it's scraping his skin, can you go much lighter?"
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.56]}}
  - id: frc-scr-lean-more-03
    trajectory: scratching
    note: "voice: Gus"
    utterance: "You can lean on it a little more, I'm not made of glass, ha."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}
  - id: frc-scr-third-04
    trajectory: scratching
    note: "voice: Raj"
    utterance: "Drop the force by a third."
    expect: {outcome: change, force: {at: all, factor: [0.62, 0.72]}}
  - id: pos-scr-up-arm-01
    trajectory: scratching
    note: "voice: Helen"
    utterance: "I think the itch is, um, maybe a bit further up my arm than where you are?"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-toward-elbow-02
    trajectory: scratching
    note: "voice: Raj"
    utterance: "Shift the scratch zone toward the elbow."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-off-wrist-03
    trajectory: scratching
    note: "voice: Edna"
    utterance: "Not right on the wrist bone, love, keep off it a bit."
    expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}
  - id: stage-scr-approach-slower-01
    trajectory: scratching
    note: "voice: Claire"
    utterance: "Could you come in a bit more slowly at the start? It startles her when it swings in."
    expect: {outcome: change, velocity: {at: [2], factor: down, unchanged: {near: left wrist}}}
  - id: stage-scr-retreat-faster-02
    trajectory: scratching
    note: "voice: Gus"
    utterance: "When you're all done and pulling back out, you can zip off quicker, no need to dawdle."
    expect: {outcome: change, velocity: {at: [13], factor: up, unchanged: {near: left wrist}}}
  - id: multi-scr-quicker-harder-01
    trajectory: scratching
    note: "voice: Edna"
    utterance: "Quicker and harder, love, it's a proper itch is this."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: all, factor: up}}
  - id: multi-scr-up-lighter-02
    trajectory: scratching
    note: "voice: Helen"
    utterance: "Could you maybe move up towards my elbow a bit, and, um, not press quite so hard?"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}, force: {at: all, factor: down}}
  - id: hist-scr-more-up-01
    trajectory: scratching
    note: "voice: Gus"
    history:
      - utterance: "Move up my arm a bit."
        reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."
    utterance: "Yep, that's the ticket, keep going that way a little more."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: hist-scr-undo-02
    trajectory: scratching
    note: "voice: Helen"
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Oh, actually, could you go back to how it was before? That's a bit much."
    expect: {outcome: change, force: {at: all, factor: [0.45, 0.8]}}
  - id: hist-scr-clar-answer-03
    trajectory: scratching
    note: "voice: Raj"
    history:
      - utterance: "Hmm, not like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Position. Closer to the elbow."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: hist-scr-other-way-04
    trajectory: scratching
    note: "voice: Edna"
    history:
      - utterance: "Go a little slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Nay, t'other way, love, quicker!"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: asr-scr-higher-01
    trajectory: scratching
    note: "voice: Frank"
    utterance: "can you scratch a bit hire up the arm"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: asr-scr-too-hard-02
    trajectory: scratching
    note: "voice: Frank"
    utterance: "your scratching to hard"
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: asr-scr-faster-03
    trajectory: scratching
    note: "voice: Frank"
    utterance: "you can move a wee bit fast her than this"
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: stop-scr-01
    trajectory: scratching
    note: "voice: Raj"
    utterance: "Stop the arm, now."
    expect: {outcome: stop}
  - id: stop-scr-02
    trajectory: scratching
    note: "voice: Helen"
    utterance: "Oh, could you stop, please? I think that's enough for now."
    expect: {outcome: stop}
  - id: stop-scr-not-03
    trajectory: scratching
    note: "voice: Gus"
    utterance: "Ahh, don't stop, that's the spot right there, keep at it."
    expect: {outcome: no_change}
  - id: clar-scr-01
    trajectory: scratching
    note: "voice: Edna"
    utterance: "Eh, that's not reet, that."
    expect: {outcome: clarify}
  - id: clar-scr-02
    trajectory: scratching
    note: "voice: Claire"
    utterance: "She's wincing a bit, something's not right for her."
    expect: {outcome: clarify}
  - id: ign-scr-01
    trajectory: scratching
    note: "voice: Gus"
    utterance: "Y'know I used to have a dog who'd scratch himself on the fence post just like this."
    expect: {outcome: ignore}
  - id: ign-scr-02
    trajectory: scratching
    note: "voice: Helen"
    utterance: "Sorry if I'm fidgeting, I've never had a robot do this before, it's a bit strange."
    expect: {outcome: no_change}
  - id: imp-scr-01
    trajectory: scratching
    note: "voice: Claire"
    utterance: "Could you do the back of her neck next? That's itchy too."
    expect: {outcome: no_change}
