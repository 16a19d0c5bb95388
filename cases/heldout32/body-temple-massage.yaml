# cases/heldout32: held-back set, never tune on it (see README.md)
cases:
  - id: vel-tmp-norush-01
    trajectory: scenes/temple-massage.yaml
    utterance: "Nice slow circles, there's no rush."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-tmp-touch-02
    trajectory: scenes/temple-massage.yaml
    utterance: "You could go a touch quicker, dear."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-tmp-left-slow-03
    trajectory: scenes/temple-massage.yaml
    utterance: "Slow right down on my left temple, that's where the headache sits."
    expect:
      outcome: change
      velocity: {at: {near: left temple}, factor: down}
  - id: vel-tmp-thirty-04
    trajectory: scenes/temple-massage.yaml
    utterance: "Could you go about thirty percent faster?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.35]}
  - id: frc-tmp-hardly-01
    trajectory: scenes/temple-massage.yaml
    utterance: "Press a little harder, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-tmp-forehead-02
    trajectory: scenes/temple-massage.yaml
    utterance: "Far too much pressure on my forehead."
    expect:
      outcome: change
      force: {at: {near: forehead}, factor: [0.33, 0.56]}
  - id: frc-tmp-right-side-03
    trajectory: scenes/temple-massage.yaml
    utterance: "Lighter on the right side of my head."
    expect:
      outcome: change
      force: {at: {near: right temple}, factor: down}
  - id: frc-tmp-left-sore-04
    trajectory: scenes/temple-massage.yaml
    utterance: "Push in a bit more on the left side, that's the sore one."
    expect:
      outcome: change
      force: {at: {near: left temple}, factor: [1.05, 1.6]}
  - id: frc-tmp-half-05
    trajectory: scenes/temple-massage.yaml
    utterance: "Half the pressure all round, if you would."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-tmp-higher-01
    trajectory: scenes/temple-massage.yaml
    utterance: "A little higher on both sides, please."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 16, 17, 18, 19, 20, 21, 22, 23], direction: up}
  - id: pos-tmp-ears-02
    trajectory: scenes/temple-massage.yaml
    utterance: "Further back, towards my ears."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 16, 17, 18, 19, 20, 21, 22, 23], direction: back}
  - id: pos-tmp-eye-03
    trajectory: scenes/temple-massage.yaml
    utterance: "You're a bit close to my left eye there."
    expect:
      outcome: change
      position: {at: {closest: left eye, count: 4}, away_from: left eye}
  - id: pos-tmp-forward-04
    trajectory: scenes/temple-massage.yaml
    utterance: "A touch further forward on my temples."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 16, 17, 18, 19, 20, 21, 22, 23], direction: forward}
  - id: pos-tmp-middle-05
    trajectory: scenes/temple-massage.yaml
    utterance: "Come in nearer the middle of my forehead."
    expect:
      outcome: change
      position: {at: {near: forehead}, toward: forehead}
  - id: pos-tmp-lower-right-06
    trajectory: scenes/temple-massage.yaml
    utterance: "Go a bit lower on my right temple."
    expect:
      outcome: change
      position: {at: {near: right temple}, direction: down}
  - id: pos-tmp-catching-ear-07
    trajectory: scenes/temple-massage.yaml
    utterance: "Not quite so close to my right ear, you're catching it."
    expect:
      outcome: change
      position: {at: {closest: right ear, count: 4}, away_from: right ear}
  - id: stage-tmp-flinch-01
    trajectory: scenes/temple-massage.yaml
    utterance: "Can you come in more slowly at the start? It makes me flinch."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-tmp-whizz-02
    trajectory: scenes/temple-massage.yaml
    utterance: "On the way out you can whizz off faster."
    expect:
      outcome: change
      velocity: {at: [24, 25], factor: up, unchanged: [16, 17, 18, 19, 20, 21, 22, 23]}
  - id: stage-tmp-brisker-03
    trajectory: scenes/temple-massage.yaml
    utterance: "Bit brisker when you first come over, please."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [1.05, 1.6], unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: multi-tmp-slow-firm-01
    trajectory: scenes/temple-massage.yaml
    utterance: "Slower, and a bit firmer."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-tmp-forehead-higher-02
    trajectory: scenes/temple-massage.yaml
    utterance: "Go lighter on my forehead and a little higher on the temples."
    expect:
      outcome: change
      force: {at: {near: forehead}, factor: down}
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 16, 17, 18, 19, 20, 21, 22, 23], direction: up}
  - id: multi-tmp-faster-back-03
    trajectory: scenes/temple-massage.yaml
    utterance: "Faster, and further back towards my ears."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 16, 17, 18, 19, 20, 21, 22, 23], direction: back}
  - id: multi-tmp-left-gentle-slow-04
    trajectory: scenes/temple-massage.yaml
    utterance: "Much gentler on the left and slow it down everywhere."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: left temple}, factor: [0.33, 0.56]}
  - id: hist-tmp-even-more-01
    trajectory: scenes/temple-massage.yaml
    history:
      - utterance: "Bit firmer on the temples."
        reply: "left temple:\n    force: 1.5\nright temple:\n    force: 1.5\nI'm pressing a little firmer on your temples."
    utterance: "Ooh, yes, even more than that."
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 16, 17, 18, 19, 20, 21, 22, 23], factor: up}
  - id: hist-tmp-too-high-02
    trajectory: scenes/temple-massage.yaml
    history:
      - utterance: "Higher, please."
        reply: "global:\n    shift:\n        up: 0.02\nI'm moving higher."
    utterance: "No, that's too high now, back down a bit."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 16, 17, 18, 19, 20, 21, 22, 23], direction: down}
  - id: hist-tmp-answer-03
    trajectory: scenes/temple-massage.yaml
    history:
      - utterance: "Hmm. Not sure about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's just a wee bit quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-tmp-put-back-04
    trajectory: scenes/temple-massage.yaml
    history:
      - utterance: "Go much slower."
        reply: "global:\n    velocity: 1/3.0\nI'm going much slower."
    utterance: "Oh, that's far too slow, put it back how it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 3.05]}
  - id: asr-tmp-tempos-01
    trajectory: scenes/temple-massage.yaml
    utterance: "a bit softer on my tempos please"
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 16, 17, 18, 19, 20, 21, 22, 23], factor: [0.6, 0.95]}
  - id: asr-tmp-slowher-02
    trajectory: scenes/temple-massage.yaml
    utterance: "can you go slow her"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-tmp-fourhead-03
    trajectory: scenes/temple-massage.yaml
    utterance: "press a bit hard or on my four head"
    expect:
      outcome: change
      force: {at: {near: forehead}, factor: [1.05, 1.6]}
  - id: asr-tmp-hire-04
    trajectory: scenes/temple-massage.yaml
    utterance: "little hire on the right side"
    expect:
      outcome: change
      position: {at: {near: right temple}, direction: up}
  - id: asr-tmp-lift-05
    trajectory: scenes/temple-massage.yaml
    utterance: "go quick or round the lift temple"
    expect:
      outcome: change
      velocity: {at: {near: left temple}, factor: up}
  - id: stop-tmp-sick-01
    trajectory: scenes/temple-massage.yaml
    utterance: "Stop please, I feel a bit sick."
    expect:
      outcome: stop
  - id: stop-tmp-better-02
    trajectory: scenes/temple-massage.yaml
    utterance: "Okay, stop now, my head's feeling better."
    expect:
      outcome: stop
  - id: stop-tmp-door-03
    trajectory: scenes/temple-massage.yaml
    utterance: "Hang on, stop, there's someone at the door."
    expect:
      outcome: stop
  - id: stop-tmp-dont-04
    trajectory: scenes/temple-massage.yaml
    utterance: "Don't stop, that's absolute heaven."
    expect:
      outcome: no_change
  - id: clar-tmp-unsure-01
    trajectory: scenes/temple-massage.yaml
    utterance: "Hmm, I'm not sure I like that, dear."
    expect:
      outcome: clarify
  - id: clar-tmp-right-wrong-02
    trajectory: scenes/temple-massage.yaml
    utterance: "Something's not right around my right temple."
    expect:
      outcome: clarify
  - id: clar-tmp-odd-03
    trajectory: scenes/temple-massage.yaml
    utterance: "Er... no, that's odd."
    expect:
      outcome: clarify
  - id: ign-tmp-breakfast-01
    trajectory: scenes/temple-massage.yaml
    utterance: "I've had this headache since breakfast."
    expect:
      outcome: ignore
  - id: ign-tmp-cat-02
    trajectory: scenes/temple-massage.yaml
    utterance: "The cat's sat on my feet again, bless her."
    expect:
      outcome: ignore
  - id: ign-tmp-agency-03
    trajectory: scenes/temple-massage.yaml
    utterance: "Are you one of the new ones from the agency?"
    expect:
      outcome: no_change
  - id: imp-tmp-shoulders-01
    trajectory: scenes/temple-massage.yaml
    utterance: "Could you rub my shoulders after this?"
    expect:
      outcome: no_change
  - id: imp-tmp-lavender-02
    trajectory: scenes/temple-massage.yaml
    utterance: "Can you put some of that lavender oil on first?"
    expect:
      outcome: no_change
