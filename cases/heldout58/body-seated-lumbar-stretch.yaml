# cases/heldout58: held-back set, never tune on it (see README.md)
cases:
  - id: vel-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Could you go a touch quicker? This is taking forever."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Slower, please, I want to actually feel it stretching."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Take your time over my tailbone, it's a bit tender."
    expect:
      outcome: change
      velocity: {at: {near: tailbone}, factor: down, unchanged: {near: lower back}}
  - id: vel-lumb-04
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Way too slow, get a move on, would you."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: frc-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Lean in harder, I can hardly feel anything."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "That's far too much pressure."
    expect:
      outcome: change
      force: {at: all, factor: [0.3, 0.6]}
  - id: frc-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Go easy on my left hip, I had it replaced last year."
    expect:
      outcome: change
      force: {at: {near: left hip}, factor: down, unchanged: {near: right hip}}
  - id: frc-lumb-04
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Just a fraction firmer in the small of my back."
    expect:
      outcome: change
      force: {at: {near: lower back}, factor: [1.05, 1.6], unchanged: {near: left hip}}
  - id: frc-lumb-05
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Less force on both hips, please."
    expect:
      outcome: change
      force: {at: [8, 12], factor: down, unchanged: {near: lower back}}
  - id: pos-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Shift yourself over to my left a bit."
    expect:
      outcome: change
      position: {at: {near: lower back}, direction: left}
  - id: pos-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "A little more to my right, that's where it aches."
    expect:
      outcome: change
      position: {at: {near: lower back}, direction: right}
  - id: pos-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Could you work a bit further up my back?"
    expect:
      outcome: change
      position: {at: {near: lower back}, direction: up}
  - id: pos-lumb-04
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Lower, down nearer my tailbone."
    expect:
      outcome: change
      position: {at: {near: lower back}, toward: tailbone}
  - id: pos-lumb-05
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Stay further off my right hip, it's the arthritic one."
    expect:
      outcome: change
      position: {at: {near: right hip}, away_from: right hip}
  - id: pos-lumb-06
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "On that left side, get a bit nearer the hip."
    expect:
      outcome: change
      position: {at: {near: left hip}, toward: left hip}
  - id: stage-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Ease off the speed as you come up behind me, it's unnerving."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12]}
  - id: stage-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "You can leave a lot quicker once you've finished."
    expect:
      outcome: change
      velocity: {at: [14, 15], factor: [1.8, 3.0], unchanged: [3, 4, 7, 8, 11, 12]}
  - id: stage-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "On your way in, slow down just a smidge."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.6, 0.95], unchanged: [3, 4, 7, 8, 11, 12]}
  - id: multi-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Slower, but push harder."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: up}
  - id: multi-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Gentler on my tailbone, and a bit quicker overall."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: tailbone}, factor: down, unchanged: {near: lower back}}
  - id: multi-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Move a bit to the right and press more lightly."
    expect:
      outcome: change
      force: {at: all, factor: down}
      position: {at: {near: lower back}, direction: right}
  - id: multi-lumb-04
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Much slower coming in, and much softer on my left hip."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.3, 0.6], unchanged: [3, 4, 7, 8, 11, 12]}
      force: {at: {near: left hip}, factor: [0.3, 0.62], unchanged: {near: right hip}}
  - id: hist-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Mm, lovely, a tad more of that."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    history:
      - utterance: "Go slower."
        reply: "global:\n    velocity: 1/2.0\nI'm going half as fast."
    utterance: "Undo that, it was nicer the way it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.5, 2.6]}
  - id: hist-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    history:
      - utterance: "Move to the left a bit."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
    utterance: "No no, the opposite way, dear."
    expect:
      outcome: change
      position: {at: {near: lower back}, direction: right}
  - id: hist-lumb-04
    trajectory: scenes/seated-lumbar-stretch.yaml
    history:
      - utterance: "Ugh, my left hip doesn't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your left hip?"
    utterance: "Less pushing on it."
    expect:
      outcome: change
      force: {at: {near: left hip}, factor: down, unchanged: {near: right hip}}
  - id: hist-lumb-05
    trajectory: scenes/seated-lumbar-stretch.yaml
    history:
      - utterance: "Slow down on my lower back."
        reply: "lower back:\n    velocity: 1/2.0\nI'm slowing down at your lower back."
    utterance: "And the same for my tailbone."
    expect:
      outcome: change
      velocity: {at: {near: tailbone}, factor: down, unchanged: {near: lower back}}
  - id: asr-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "press hard her on my lower bag"
    expect:
      outcome: change
      force: {at: {near: lower back}, factor: up, unchanged: {near: right hip}}
  - id: asr-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "bit more two the left"
    expect:
      outcome: change
      position: {at: {near: lower back}, direction: left}
  - id: asr-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "slower on the tale bone"
    expect:
      outcome: change
      velocity: {at: {near: tailbone}, factor: down, unchanged: {near: lower back}}
  - id: asr-lumb-04
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "can you go slow a please"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-lumb-05
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "less pressure on my write hip"
    expect:
      outcome: change
      force: {at: {near: right hip}, factor: down, unchanged: {near: left hip}}
  - id: stop-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Stop, that's pinching something."
    expect:
      outcome: stop
  - id: stop-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Please stop for a minute, I need to cough."
    expect:
      outcome: stop
  - id: stop-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Whoa, whoa, stop!"
    expect:
      outcome: stop
  - id: stop-lumb-04
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Stop going so close to my tailbone."
    expect:
      outcome: change
      position: {at: {near: tailbone}, away_from: tailbone}
  - id: clar-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Nope, that's still not quite it."
    expect:
      outcome: clarify
  - id: clar-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Something about my lower back feels off."
    expect:
      outcome: clarify
  - id: clar-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Hmm, can we try it a different way?"
    expect:
      outcome: clarify
  - id: ign-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "I used to teach PE, you know, forty years of it."
    expect:
      outcome: ignore
  - id: ign-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "What time is my physio appointment?"
    expect:
      outcome: no_change
  - id: ign-lumb-03
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "My back's been playing up ever since I moved house."
    expect:
      outcome: no_change
  - id: imp-lumb-01
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Can you do my neck as well while you're there?"
    expect:
      outcome: no_change
  - id: imp-lumb-02
    trajectory: scenes/seated-lumbar-stretch.yaml
    utterance: "Put some heat on it, would you?"
    expect:
      outcome: no_change
