# cases/heldout11: held-back set, never tune on it (see README.md)
# writer B, scene: electric-razor shave of the right side of the face (scenes/face-shave.yaml)
cases:
  - id: vel-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "Could you go a wee bit slower, please? My skin's gone ever so thin."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "Whoa, you're rushing me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-shave-03
    trajectory: scenes/face-shave.yaml
    utterance: "Much slower round the chin, that's where I always used to nick myself."
    expect:
      outcome: change
      velocity: {at: {closest: chin, count: 1}, factor: [0.33, 0.56], unchanged: [1, 14]}
  - id: vel-shave-04
    trajectory: scenes/face-shave.yaml
    utterance: "Speed up a touch, would you, my daughter's picking me up at ten."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-shave-05
    trajectory: scenes/face-shave.yaml
    utterance: "Can you take it nice and slow along my jawline?"
    expect:
      outcome: change
      velocity: {at: {near: right jaw}, factor: down, unchanged: [1, 14]}
  - id: vel-shave-06
    trajectory: scenes/face-shave.yaml
    utterance: "Go twice as fast, honestly, this is taking forever."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-shave-07
    trajectory: scenes/face-shave.yaml
    utterance: "It's a snail's pace, this. You can go quicker than that."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: frc-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "Ooh, that's pressing too hard on my cheekbone."
    expect:
      outcome: change
      force: {at: {near: right cheek}, factor: down}
  - id: frc-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "Press a little firmer, it's leaving stubble behind."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-shave-03
    trajectory: scenes/face-shave.yaml
    utterance: "Lighter on my neck please, it's tender there."
    expect:
      outcome: change
      force: {at: {near: neck}, factor: down}
  - id: frc-shave-04
    trajectory: scenes/face-shave.yaml
    utterance: "You can push harder than that, dear, I won't break."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-shave-05
    trajectory: scenes/face-shave.yaml
    utterance: "Far too heavy-handed, that was."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-shave-06
    trajectory: scenes/face-shave.yaml
    utterance: "Just ease off the pressure a tiny bit around my jaw."
    expect:
      outcome: change
      force: {at: {near: right jaw}, factor: [0.6, 0.95]}
  - id: pos-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "Stay closer to the jawline, you keep drifting off it."
    expect:
      outcome: change
      position: {at: {near: right jaw}, toward: right jaw}
  - id: pos-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "Mind my lips, don't go so close to my mouth."
    expect:
      outcome: change
      position: {at: {closest: mouth, count: 1}, away_from: mouth}
  - id: pos-shave-03
    trajectory: scenes/face-shave.yaml
    utterance: "Get right in under my chin, you're missing a patch there."
    expect:
      outcome: change
      position: {at: {near: chin}, toward: chin}
  - id: pos-shave-04
    trajectory: scenes/face-shave.yaml
    utterance: "You're too low on my neck, come up a bit."
    expect:
      outcome: change
      position: {at: {near: neck}, toward: chin}
  - id: pos-shave-05
    trajectory: scenes/face-shave.yaml
    utterance: "Closer to my ear, you've missed the bit by my sideburn."
    expect:
      outcome: change
      position: {at: {closest: right ear, count: 2}, toward: right ear}
  - id: pos-shave-06
    trajectory: scenes/face-shave.yaml
    utterance: "A bit lower down on my cheek, please."
    expect:
      outcome: change
      position: {at: {near: right cheek}, toward: right jaw}
  - id: stage-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "Slower as you come towards my face, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 7, 8, 9, 11, 12]}
  - id: stage-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "You can whizz off quicker once you're done."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 7, 8, 9, 11, 12]}
  - id: stage-shave-03
    trajectory: scenes/face-shave.yaml
    utterance: "On the way back could you go slower, I don't like it swinging past me."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: down, unchanged: [3, 4, 5, 7, 8, 9, 11, 12]}
  - id: stage-shave-04
    trajectory: scenes/face-shave.yaml
    utterance: "Faster at the beginning, when you're reaching over to me."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 7, 8, 9, 11, 12]}
  - id: multi-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "Slower, and a bit lighter too, please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "Go a bit faster, but lighter on my neck."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: neck}, factor: down}
  - id: multi-shave-03
    trajectory: scenes/face-shave.yaml
    utterance: "Closer in under the chin, and slow down when you're there."
    expect:
      outcome: change
      velocity: {at: {near: chin}, factor: down, unchanged: [1, 14]}
      position: {at: {near: chin}, toward: chin}
  - id: hist-shave-01
    trajectory: scenes/face-shave.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Mm, a tad more of that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-shave-02
    trajectory: scenes/face-shave.yaml
    history:
      - utterance: "Softer on my jaw."
        reply: "right jaw:\n    force: 1/2.0\nI'll be gentler on your jaw."
    utterance: "No, I meant my cheek, not the jaw."
    expect:
      outcome: change
      force: {at: {closest: right cheek, count: 1}, factor: down}
  - id: hist-shave-03
    trajectory: scenes/face-shave.yaml
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Oh, that's too quick now, put it back how it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: hist-shave-04
    trajectory: scenes/face-shave.yaml
    history:
      - utterance: "That's not nice on my chin."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your chin?"
    utterance: "It's just going too fast there."
    expect:
      outcome: change
      velocity: {at: {near: chin}, factor: down, unchanged: [1, 14]}
  - id: hist-shave-05
    trajectory: scenes/face-shave.yaml
    history:
      - utterance: "Come in closer to my jawline."
        reply: "right jaw:\n    attract: 2.0\nI'm moving closer to your jawline."
    utterance: "Oops, wrong way, wrong way!"
    expect:
      outcome: change
      position: {at: {near: right jaw}, away_from: right jaw}
  - id: asr-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "slow down around my shin please"
    expect:
      outcome: change
      velocity: {at: {near: chin}, factor: down, unchanged: [1, 14]}
    note: "shin: misheard chin (no shin here)"
  - id: asr-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "be more gentle on my cheque"
    expect:
      outcome: change
      force: {at: {near: right cheek}, factor: down}
    note: "cheque: cheek"
  - id: asr-shave-03
    trajectory: scenes/face-shave.yaml
    utterance: "could you go a bit quick her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: stop-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "Stop! Stop, you've nicked me."
    expect:
      outcome: stop
  - id: stop-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "Please stop now, I need to cough."
    expect:
      outcome: stop
  - id: stop-shave-03
    trajectory: scenes/face-shave.yaml
    utterance: "Right, that's enough, stop please."
    expect:
      outcome: stop
  - id: stop-shave-04
    trajectory: scenes/face-shave.yaml
    utterance: "Stop pushing so hard on my chin."
    expect:
      outcome: change
      force: {at: {near: chin}, factor: down}
    note: "not a stop"
  - id: stop-shave-05
    trajectory: scenes/face-shave.yaml
    utterance: "Stop rushing me, would you, there's no fire."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
    note: "not a stop"
  - id: clar-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "Hmm, that doesn't feel quite right to me, dear."
    expect:
      outcome: clarify
  - id: clar-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "Ooh, I'm not sure about that bit by my jaw."
    expect:
      outcome: clarify
  - id: clar-shave-03
    trajectory: scenes/face-shave.yaml
    utterance: "Can you do it a different way?"
    expect:
      outcome: clarify
  - id: ign-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "My late husband always shaved with a cut-throat razor, you know."
    expect:
      outcome: ignore
  - id: ign-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "Oh lovely, the radio's playing my song."
    expect:
      outcome: ignore
  - id: imp-shave-01
    trajectory: scenes/face-shave.yaml
    utterance: "Could you trim my eyebrows while you're at it?"
    expect:
      outcome: no_change
  - id: imp-shave-02
    trajectory: scenes/face-shave.yaml
    utterance: "Put a splash more aftershave on, will you."
    expect:
      outcome: no_change
