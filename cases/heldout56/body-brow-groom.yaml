# cases/heldout56: held-back set, never tune on it (see README.md)
cases:
  - id: vel-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "Ooh, steady on, that's a bit quick for my liking."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "Get a wiggle on, pet, my tea's going cold."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "Much, much slower please, I get nervous with things this close to my eyes."
    expect:
      outcome: change
      velocity: {at: {near: right eyebrow}, factor: [0.33, 0.6]}
  - id: vel-brow-04
    trajectory: scenes/brow-groom.yaml
    utterance: "Can you dial the speed back about twenty percent?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.75, 0.85]}
  - id: vel-brow-05
    trajectory: scenes/brow-groom.yaml
    utterance: "That's fine, maybe just a tad quicker."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: frc-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "You're barely touching me, I can't even feel the brush."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "Ow, lighter, that's scratchy."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "A wee bit more pressure would be nice."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-brow-04
    trajectory: scenes/brow-groom.yaml
    utterance: "Way too rough, you're practically pulling the hairs out!"
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-brow-05
    trajectory: scenes/brow-groom.yaml
    utterance: "Halve the pressure on the brush, please."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "Go a smidge higher, you're nearly on my eyelid."
    expect:
      outcome: change
      position: {at: {near: right eyebrow}, direction: up}
  - id: pos-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "Bit more to the left, you're going off the end of the brow."
    expect:
      outcome: change
      position: {at: {near: right eyebrow}, direction: left}
  - id: pos-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "Keep that brush well clear of my eye, would you."
    expect:
      outcome: change
      position: {at: {near: right eyebrow}, away_from: right eye}
  - id: pos-brow-04
    trajectory: scenes/brow-groom.yaml
    utterance: "Start a little further in, closer to my nose."
    expect:
      outcome: change
      position: {at: [6, 11, 16], toward: nose}
  - id: pos-brow-05
    trajectory: scenes/brow-groom.yaml
    utterance: "You're going too far out towards my temple."
    expect:
      outcome: change
      position: {at: [6, 11, 16], away_from: right temple}
  - id: pos-brow-06
    trajectory: scenes/brow-groom.yaml
    utterance: "Drop it down a touch, you're doing my forehead rather than the brow."
    expect:
      outcome: change
      position: {at: {near: right eyebrow}, direction: down}
  - id: stage-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "Come in slower when you're heading for my face."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [4, 5, 6, 9, 10, 11, 14, 15, 16]}
  - id: stage-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "When you pull away afterwards you can go quicker."
    expect:
      outcome: change
      velocity: {at: [18], factor: up, unchanged: [4, 5, 6, 9, 10, 11, 14, 15, 16]}
  - id: stage-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "On the way in could you come a bit faster? It's the waiting that gets to me."
    expect:
      outcome: change
      velocity: {at: [2], factor: [1.05, 1.6], unchanged: [4, 5, 6, 9, 10, 11, 14, 15, 16]}
  - id: multi-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "Slower and gentler, please, it's a sensitive spot."
    expect:
      outcome: change
      velocity: {at: {near: right eyebrow}, factor: down}
      force: {at: all, factor: down}
  - id: multi-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "Bit firmer, and aim a touch higher on the brow."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: right eyebrow}, direction: up}
  - id: multi-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "Go slower and shift over to the left a bit."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: right eyebrow}, direction: left}
  - id: multi-brow-04
    trajectory: scenes/brow-groom.yaml
    utterance: "Softer with the brush and not so near my eye."
    expect:
      outcome: change
      force: {at: all, factor: down}
      position: {at: {near: right eyebrow}, away_from: right eye}
  - id: hist-brow-01
    trajectory: scenes/brow-groom.yaml
    history:
      - utterance: "Slow down a little."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Ooh, I think it wants a bit more than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: hist-brow-02
    trajectory: scenes/brow-groom.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "No, go back to how it was, that was better."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: hist-brow-03
    trajectory: scenes/brow-groom.yaml
    history:
      - utterance: "Hmm, I'm not sure about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's the speed, it's a bit too fast for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-brow-04
    trajectory: scenes/brow-groom.yaml
    history:
      - utterance: "Move it up a bit."
        reply: "global:\n    shift:\n        up: 0.01\nI'm moving up a little."
    utterance: "Oops, wrong way, I meant down."
    expect:
      outcome: change
      position: {at: {near: right eyebrow}, direction: down}
  - id: hist-brow-05
    trajectory: scenes/brow-groom.yaml
    history:
      - utterance: "Gentler please."
        reply: "global:\n    force: 1/2.0\nI'm being gentler."
    utterance: "Hmm, now I can hardly feel it, put a little back."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 2.05]}
  - id: asr-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "can you go a little slow or with the brush"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "less pressure on my highbrow please"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "move it up a bit your on my eye lid"
    expect:
      outcome: change
      position: {at: {near: right eyebrow}, direction: up}
  - id: asr-brow-04
    trajectory: scenes/brow-groom.yaml
    utterance: "be a bit more gentile with it"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "Stop, stop, I need to sneeze!"
    expect:
      outcome: stop
  - id: stop-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "Can you stop a second? Something's gone in my eye."
    expect:
      outcome: stop
  - id: stop-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "Whoa whoa, stop, you've caught a hair!"
    expect:
      outcome: stop
  - id: stop-brow-04
    trajectory: scenes/brow-groom.yaml
    utterance: "Stop rushing, I'm not going anywhere."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "Ooh, that feels a bit funny."
    expect:
      outcome: clarify
  - id: clar-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "Something's off with my eyebrow."
    expect:
      outcome: clarify
  - id: clar-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "No, no, not like that, sweetheart."
    expect:
      outcome: clarify
  - id: ign-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "My granddaughter usually does this for me, she's ever so good at it."
    expect:
      outcome: ignore
  - id: ign-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "Do you know if they're forecasting rain this afternoon?"
    expect:
      outcome: ignore
  - id: ign-brow-03
    trajectory: scenes/brow-groom.yaml
    utterance: "Everyone says I've got my father's eyebrows."
    expect:
      outcome: ignore
  - id: imp-brow-01
    trajectory: scenes/brow-groom.yaml
    utterance: "Can you pluck out that long grey one while you're there?"
    expect:
      outcome: no_change
  - id: imp-brow-02
    trajectory: scenes/brow-groom.yaml
    utterance: "Could you tint them a shade darker?"
    expect:
      outcome: no_change
