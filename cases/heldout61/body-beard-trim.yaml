# cases/heldout61: held-back set, never tune on it (see README.md)
cases:
  - id: vel-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "Half the speed, please, I want to watch what you're doing in the mirror."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "You could go a smidge quicker."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "This is taking forever, can you hurry it up?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-brd-04
    trajectory: scenes/beard-trim.yaml
    utterance: "Go slower under my chin, it's ticklish there."
    expect:
      outcome: change
      velocity: {at: {near: chin}, factor: down}
  - id: vel-brd-05
    trajectory: scenes/beard-trim.yaml
    utterance: "Whoa, way too fast by my ear!"
    expect:
      outcome: change
      velocity: {at: {near: left ear}, factor: [0.33, 0.56]}
  - id: frc-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "Lighter, it's dragging on my skin."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "Twice as firm, if you would, it's barely cutting."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}
  - id: frc-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "Much gentler on the jawline, please, I've got a bit of a shaving rash."
    expect:
      outcome: change
      force: {at: {near: left jaw}, factor: [0.33, 0.56]}
  - id: frc-brd-04
    trajectory: scenes/beard-trim.yaml
    utterance: "You can push a bit harder on my neck, it's fine."
    expect:
      outcome: change
      force: {at: {near: neck}, factor: [1.05, 1.6]}
  - id: pos-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "Move it a wee bit more to the left."
    expect:
      outcome: change
      position: {at: {near: left jaw}, direction: left}
  - id: pos-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "Bit lower on the jaw, you're riding up onto my cheekbone."
    expect:
      outcome: change
      position: {at: {near: left jaw}, direction: down}
  - id: pos-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "Come further forward, toward my chin."
    expect:
      outcome: change
      position: {at: {near: left jaw}, toward: chin}
  - id: pos-brd-04
    trajectory: scenes/beard-trim.yaml
    utterance: "Keep off my lips, will you."
    expect:
      outcome: change
      position: {at: {closest: mouth, count: 2}, away_from: mouth}
  - id: pos-brd-05
    trajectory: scenes/beard-trim.yaml
    utterance: "Go a bit further up from my neck, nearer the chin."
    expect:
      outcome: change
      position: {at: {near: neck}, toward: chin}
  - id: pos-brd-06
    trajectory: scenes/beard-trim.yaml
    utterance: "Move back a touch, toward the ear."
    expect:
      outcome: change
      position: {at: {near: left jaw}, toward: left ear}
  - id: pos-brd-07
    trajectory: scenes/beard-trim.yaml
    utterance: "A fraction higher on the chin."
    expect:
      outcome: change
      position: {at: {near: chin}, direction: up}
  - id: stage-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "Could you come at my face a bit slower? It's unnerving."
    expect:
      outcome: change
      velocity: {at: [2], factor: [0.6, 0.95], unchanged: [3, 4, 5, 6, 8, 9]}
  - id: stage-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "Once you've finished, back off nice and quick."
    expect:
      outcome: change
      velocity: {at: [10], factor: up, unchanged: [3, 4, 5, 6, 8, 9]}
  - id: stage-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "Don't go whipping away afterwards, take it slow as you leave."
    expect:
      outcome: change
      velocity: {at: [10], factor: down, unchanged: [3, 4, 5, 6, 8, 9]}
  - id: multi-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "Slow down and press a little lighter."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "Faster along the jaw but go easy on my neck."
    expect:
      outcome: change
      velocity: {at: {near: left jaw}, factor: up}
      force: {at: {near: neck}, factor: down}
  - id: multi-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "Bit further left and a bit quicker."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: left jaw}, direction: left}
  - id: hist-brd-01
    trajectory: scenes/beard-trim.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Yeah, a tad more of that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-brd-02
    trajectory: scenes/beard-trim.yaml
    history:
      - utterance: "Move a bit to the right."
        reply: "global:\n    shift:\n        right: 0.03\nI'm moving a little to the right."
    utterance: "No, the other way, you daft thing."
    expect:
      outcome: change
      position: {at: {near: left jaw}, direction: left}
  - id: hist-brd-03
    trajectory: scenes/beard-trim.yaml
    history:
      - utterance: "Ooh, I'm not sure about that on my chin."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your chin?"
    utterance: "Just don't push so hard there."
    expect:
      outcome: change
      force: {at: {near: chin}, factor: down}
  - id: hist-brd-04
    trajectory: scenes/beard-trim.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Forget that, go back to how you had it."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.56]}
  - id: hist-brd-05
    trajectory: scenes/beard-trim.yaml
    history:
      - utterance: "Go slower near my ear."
        reply: "left ear:\n    velocity: 1/2.0\nI'm slowing down near your ear."
    utterance: "Sorry, I meant near my chin."
    expect:
      outcome: change
      velocity: {at: {near: chin}, factor: down}
  - id: asr-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "go slower on my shin please"
    expect:
      outcome: change
      velocity: {at: {near: chin}, factor: down}
  - id: asr-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "your pressing to hard on my beard"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "come down onto my next a bit"
    expect:
      outcome: change
      position: {at: {near: chin}, toward: neck}
  - id: asr-brd-04
    trajectory: scenes/beard-trim.yaml
    utterance: "soft her around the jaw line"
    expect:
      outcome: change
      force: {at: {near: left jaw}, factor: down}
  - id: asr-brd-05
    trajectory: scenes/beard-trim.yaml
    utterance: "bit more to the lift please"
    expect:
      outcome: change
      position: {at: {near: left jaw}, direction: left}
  - id: stop-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "Stop, stop, you've nicked me!"
    expect:
      outcome: stop
  - id: stop-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "Please stop, my nose is itching like mad."
    expect:
      outcome: stop
  - id: stop-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "That's enough trimming now, stop."
    expect:
      outcome: stop
  - id: stop-brd-04
    trajectory: scenes/beard-trim.yaml
    utterance: "Don't you stop now, you've nearly got the whole side done."
    expect:
      outcome: no_change
  - id: clar-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "Ehh, I'm not keen on that at all."
    expect:
      outcome: clarify
  - id: clar-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "That doesn't feel right on my cheek."
    expect:
      outcome: clarify
  - id: clar-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "That's not how I usually have it done."
    expect:
      outcome: clarify
  - id: ign-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "My wife says I look like a tramp with this beard."
    expect:
      outcome: ignore
  - id: ign-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "Did the paper come yet, love?"
    expect:
      outcome: ignore
  - id: ign-brd-03
    trajectory: scenes/beard-trim.yaml
    utterance: "I had a moustache back in the seventies, you know."
    expect:
      outcome: ignore
  - id: imp-brd-01
    trajectory: scenes/beard-trim.yaml
    utterance: "Put a number two guard on it, would you?"
    expect:
      outcome: no_change
  - id: imp-brd-02
    trajectory: scenes/beard-trim.yaml
    utterance: "Can you tidy my eyebrows while you're up there?"
    expect:
      outcome: no_change
