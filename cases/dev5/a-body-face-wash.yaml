# cases/dev5: held-back set, never tune on it (see README.md)
# writer A: face washing with a flannel (scenes/face-wash.yaml)
cases:
  - id: vel-face-mile-01
    trajectory: scenes/face-wash.yaml
    utterance: "You're going a mile a minute, slow down."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-face-tea-02
    trajectory: scenes/face-wash.yaml
    utterance: "Could you get a move on? My tea's going cold."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-face-eyes-03
    trajectory: scenes/face-wash.yaml
    utterance: "Round my eyes, nice and slow, I'm a bit nervous of it."
    expect:
      outcome: change
      velocity: {at: [6, 7], factor: down, unchanged: [1, 14]}
  - id: vel-face-shade-04
    trajectory: scenes/face-wash.yaml
    utterance: "Just a shade quicker, you're doing fine."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: frc-face-cream-01
    trajectory: scenes/face-wash.yaml
    utterance: "Rub a bit harder on my forehead, there's still cream on it."
    expect:
      outcome: change
      force: {at: {near: forehead}, factor: [1.05, 1.8]}
  - id: frc-face-sunburnt-02
    trajectory: scenes/face-wash.yaml
    utterance: "Oof, lighter on the nose, it's a bit sunburnt."
    expect:
      outcome: change
      force: {at: {near: nose}, factor: down}
  - id: frc-face-allover-03
    trajectory: scenes/face-wash.yaml
    utterance: "That's too heavy-handed all over."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-face-porridge-04
    trajectory: scenes/face-wash.yaml
    utterance: "Firmer on the chin, there's still a bit of porridge stuck there."
    expect:
      outcome: change
      force: {at: {near: chin}, factor: up}
  - id: frc-face-cheeks-05
    trajectory: scenes/face-wash.yaml
    utterance: "My cheeks can take a bit more pressure than that."
    expect:
      outcome: change
      force: {at: {near: left cheek}, factor: [1.05, 2.3]}
  - id: pos-face-drops-01
    trajectory: scenes/face-wash.yaml
    utterance: "Keep that flannel away from my eyes, I've just had my drops put in."
    expect:
      outcome: change
      position: {at: {near: left eye}, away_from: left eye}
  - id: pos-face-hairline-02
    trajectory: scenes/face-wash.yaml
    utterance: "A bit higher, you're missing my hairline."
    expect:
      outcome: change
      position: {at: {near: forehead}, direction: up}
  - id: pos-face-leftside-03
    trajectory: scenes/face-wash.yaml
    utterance: "Bit more to my left, you're not getting the side of my face."
    expect:
      outcome: change
      position: {at: {near: left cheek}, direction: left}
  - id: pos-face-greasy-04
    trajectory: scenes/face-wash.yaml
    utterance: "Get right in by the side of my nose, that's where it gets greasy."
    expect:
      outcome: change
      position: {at: {near: left cheek}, toward: nose}
  - id: pos-face-soap-05
    trajectory: scenes/face-wash.yaml
    utterance: "Not so near my mouth, I don't fancy tasting soap."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-face-whiskers-06
    trajectory: scenes/face-wash.yaml
    utterance: "Go a little lower on my chin, underneath where the whiskers are."
    expect:
      outcome: change
      position: {at: {near: chin}, direction: down}
  - id: stage-face-alarming-01
    trajectory: scenes/face-wash.yaml
    utterance: "Come at my face more slowly at the start, it's a bit alarming."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-face-backaway-02
    trajectory: scenes/face-wash.yaml
    utterance: "After you've finished, back away slowly please, I don't like sudden movements."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-face-comein-03
    trajectory: scenes/face-wash.yaml
    utterance: "You can come in quicker, it's only once you're on my face you need to be careful."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-face-floor-01
    trajectory: scenes/face-wash.yaml
    utterance: "Slow down and go gentler, it's my face, not the kitchen floor."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-face-eyesquick-02
    trajectory: scenes/face-wash.yaml
    utterance: "Softer round the eyes, and you can go a little quicker overall."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: [6, 7], factor: down}
  - id: multi-face-touchhigher-03
    trajectory: scenes/face-wash.yaml
    utterance: "Move a touch higher and press a bit harder."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
      position: {at: all, direction: up}
  - id: hist-face-cheekundo-01
    trajectory: scenes/face-wash.yaml
    history:
      - utterance: "Press harder on my cheeks."
        reply: "left cheek:\n    force: 2.0\nright cheek:\n    force: 2.0\nI'll press harder on your cheeks."
    utterance: "Oops, too much, put it back how it was."
    expect:
      outcome: change
      force: {at: {near: left cheek}, factor: down}
  - id: hist-face-answer-02
    trajectory: scenes/face-wash.yaml
    history:
      - utterance: "That's not very nice."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Too rough by my nose."
    expect:
      outcome: change
      force: {at: {near: nose}, factor: down}
  - id: hist-face-otherway-03
    trajectory: scenes/face-wash.yaml
    history:
      - utterance: "Bit more to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "No, other way, sorry, I meant my right."
    expect:
      outcome: change
      position: {at: {near: left cheek}, direction: right}
  - id: hist-face-again-04
    trajectory: scenes/face-wash.yaml
    history:
      - utterance: "A little slower."
        reply: "global:\n    velocity: 1/1.5\nI'll slow down a little."
    utterance: "Do that again, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-face-ice-01
    trajectory: scenes/face-wash.yaml
    utterance: "not so close to my ice"
    expect:
      outcome: change
      position: {at: {near: left eye}, away_from: left eye}
  - id: asr-face-fourhead-02
    trajectory: scenes/face-wash.yaml
    utterance: "rub harder on my four head"
    expect:
      outcome: change
      force: {at: {near: forehead}, factor: up}
  - id: asr-face-checks-03
    trajectory: scenes/face-wash.yaml
    utterance: "be more gentle on my checks"
    expect:
      outcome: change
      force: {at: {near: left cheek}, factor: down}
  - id: asr-face-knows-04
    trajectory: scenes/face-wash.yaml
    utterance: "slow down round my knows"
    expect:
      outcome: change
      velocity: {at: {near: nose}, factor: down, unchanged: [1, 14]}
  - id: stop-face-soap-01
    trajectory: scenes/face-wash.yaml
    utterance: "Stop, you've got soap in my eye!"
    expect:
      outcome: stop
  - id: stop-face-blownose-02
    trajectory: scenes/face-wash.yaml
    utterance: "Oh, stop, stop, I need to blow my nose."
    expect:
      outcome: stop
  - id: stop-face-dabbing-03
    trajectory: scenes/face-wash.yaml
    utterance: "Can you stop dabbing at my eyes so hard?"
    expect:
      outcome: change
      force: {at: [6, 7], factor: down}
  - id: stop-face-yawning-04
    trajectory: scenes/face-wash.yaml
    utterance: "Don't stop on my account, I'm only yawning."
    expect:
      outcome: ignore
  - id: clar-face-funny-01
    trajectory: scenes/face-wash.yaml
    utterance: "Ooh, that's a funny feeling."
    expect:
      outcome: clarify
  - id: clar-face-nose-02
    trajectory: scenes/face-wash.yaml
    utterance: "I'm not sure about my nose, it's a bit, hmm."
    expect:
      outcome: clarify
  - id: clar-face-allwrong-03
    trajectory: scenes/face-wash.yaml
    utterance: "No, that's all wrong, that is."
    expect:
      outcome: clarify
  - id: ign-face-vicar-01
    trajectory: scenes/face-wash.yaml
    utterance: "Will I look presentable? The vicar's popping in at two."
    expect:
      outcome: no_change
  - id: ign-face-ponds-02
    trajectory: scenes/face-wash.yaml
    utterance: "I used Pond's cold cream every night for fifty years, you know."
    expect:
      outcome: ignore
  - id: imp-face-ears-01
    trajectory: scenes/face-wash.yaml
    utterance: "Can you do behind my ears as well?"
    expect:
      outcome: no_change
  - id: imp-face-warmer-02
    trajectory: scenes/face-wash.yaml
    utterance: "Make the flannel a bit warmer, it's freezing."
    expect:
      outcome: no_change
