# cases/heldout29: held-back set, never tune on it (see README.md)
cases:
  - id: vel-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Could you take it a wee bit slower? I'd like to see where it's going on."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "You're dawdling, pet, you can get a shift on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Whoa, whoa, that's way too quick for my liking."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-tape-04
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Slow down a touch going past my elbow, it's a bit tender there."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left shoulder}}
  - id: frc-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Press it on firmer, the tape's not sticking down properly."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Ooh, you're pressing a bit too hard on the top of my shoulder."
    expect:
      outcome: change
      force: {at: {near: left shoulder}, factor: down, unchanged: {near: left elbow}}
  - id: frc-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Lighter touch near my neck please, I'm ever so ticklish there."
    expect:
      outcome: change
      force: {at: {near: neck}, factor: down, unchanged: {near: left elbow}}
  - id: frc-tape-04
    trajectory: scenes/shoulder-taping.yaml
    utterance: "You can rub it on a lot harder than that, I won't break."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-tape-05
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Reduce the contact force by about twenty percent, please."
    expect:
      outcome: change
      force: {at: all, factor: [0.77, 0.83]}
  - id: pos-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Bring the second strip in a bit closer to my neck."
    expect:
      outcome: change
      position: {at: {near: neck}, toward: neck}
  - id: pos-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Keep well clear of my neck, I can't stand anything touching it."
    expect:
      outcome: change
      position: {at: {near: neck}, away_from: neck}
  - id: pos-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Could you put it a little more towards the front of my arm?"
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 11, 12], direction: forward}
  - id: pos-tape-04
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Shift it back a smidge, it's sitting too far round the front."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 11, 12], direction: back}
  - id: pos-tape-05
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Start a bit further up from my elbow, I don't want tape in the crease."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left upper arm}
  - id: pos-tape-06
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Drop it down an inch or so, it's riding up too high on the shoulder."
    expect:
      outcome: change
      position: {at: {near: left shoulder}, direction: down}
  - id: stage-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "When you're coming over to start you can come in quicker, it's only the bit on my skin that wants care."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 8, 9, 10, 11, 12]}
  - id: stage-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Go slower as you pull away after the last bit, I want to watch where you go."
    expect:
      outcome: change
      velocity: {at: [13, 14, 15], factor: down, unchanged: [3, 4, 5, 8, 9, 10, 11, 12]}
  - id: stage-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Could you zip back to where you started a bit quicker once you've finished?"
    expect:
      outcome: change
      velocity: {at: [13, 14, 15], factor: up, unchanged: [3, 4, 5, 8, 9, 10, 11, 12]}
  - id: multi-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Go slower, and press a bit more lightly too."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Quicker on the arm bit, but lighter round my neck."
    expect:
      outcome: change
      velocity: {at: {near: left upper arm}, factor: up}
      force: {at: {near: neck}, factor: down, unchanged: {near: left elbow}}
  - id: multi-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Push harder on the upper arm and keep the strip a tad further back."
    expect:
      outcome: change
      force: {at: {near: left upper arm}, factor: up, unchanged: {near: neck}}
      position: {at: [3, 4, 5, 8, 9, 10, 11, 12], direction: back}
  - id: multi-tape-04
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Half the speed and twice the pressure, that's what my physio does."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.48, 0.52]}
      force: {at: all, factor: [1.9, 2.1]}
  - id: hist-tape-01
    trajectory: scenes/shoulder-taping.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Bit more, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-tape-02
    trajectory: scenes/shoulder-taping.yaml
    history:
      - utterance: "Press harder on the tape."
        reply: "global:\n    force: 2.0\nI'm pressing twice as firmly."
    utterance: "No, that's worse, go back to how you had it."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: hist-tape-03
    trajectory: scenes/shoulder-taping.yaml
    history:
      - utterance: "Be gentler around my elbow."
        reply: "left elbow:\n    force: 1/2.0\nI'll be gentler at your elbow."
    utterance: "Sorry, I meant my shoulder, not my elbow."
    expect:
      outcome: change
      force: {at: {near: left shoulder}, factor: down}
  - id: hist-tape-04
    trajectory: scenes/shoulder-taping.yaml
    history:
      - utterance: "Hmm, that's not quite right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's the speed, it's just too fast for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-tape-05
    trajectory: scenes/shoulder-taping.yaml
    history:
      - utterance: "Move it a little more towards the front."
        reply: "global:\n    shift:\n        forward: 0.02\nI'm moving the strip a little further forward."
    utterance: "Other way, sorry, I meant towards the back."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 11, 12], direction: back}
  - id: asr-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "go a bit slow or please"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "press harder on my soldier"
    expect:
      outcome: change
      force: {at: {near: left shoulder}, factor: up, unchanged: {near: left elbow}}
  - id: asr-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "could you be more gentle by my next"
    expect:
      outcome: change
      force: {at: {near: neck}, factor: down, unchanged: {near: left elbow}}
  - id: asr-tape-04
    trajectory: scenes/shoulder-taping.yaml
    utterance: "slow or round my elbow"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left shoulder}}
  - id: asr-tape-05
    trajectory: scenes/shoulder-taping.yaml
    utterance: "a little further for word on the arm"
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 11, 12], direction: forward}
  - id: stop-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Stop! It's pulling on my hairs."
    expect:
      outcome: stop
  - id: stop-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Hang on, hang on, can you stop a second?"
    expect:
      outcome: stop
  - id: stop-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Right, that's enough for today, stop."
    expect:
      outcome: stop
  - id: stop-tape-04
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Can you stop digging in at the elbow?"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left shoulder}}
  - id: clar-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Hmm. I'm not so sure about this, love."
    expect:
      outcome: clarify
  - id: clar-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "That feels a bit funny on my shoulder."
    expect:
      outcome: clarify
  - id: clar-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Nah, not like that, that's no good."
    expect:
      outcome: clarify
  - id: ign-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "My physio says this tape can stay on for five days."
    expect:
      outcome: ignore
  - id: ign-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Is it nearly lunchtime, do you know?"
    expect:
      outcome: no_change
  - id: ign-tape-03
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Sorry, I was talking to my daughter on the phone."
    expect:
      outcome: ignore
  - id: imp-tape-01
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Can you do my right knee after this as well?"
    expect:
      outcome: no_change
  - id: imp-tape-02
    trajectory: scenes/shoulder-taping.yaml
    utterance: "Could you warm the tape up first so it's not so cold?"
    expect:
      outcome: no_change
