# cases/dev5: held-back set, never tune on it (see README.md)

cases:
  - id: vel-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Could you slow down a little? It's a bit quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "You can speed it up, love, I've got my bus at ten."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Take it much slower over the back of my head, that's where all the tangles are."
    expect:
      outcome: change
      velocity: {at: {near: back of the head}, factor: [0.33, 0.56], unchanged: [6, 12, 17]}
  - id: vel-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Slow down when you get round to my left ear."
    expect:
      outcome: change
      velocity: {at: {near: left ear}, factor: down, unchanged: [6, 12]}
  - id: vel-hair-05
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "About a third faster, please."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.28, 1.38]}
  - id: vel-hair-06
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Honestly, this is like watching paint dry."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: frc-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Brush a bit harder, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Ow, that's pulling. Gentler, please."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Not so hard over my left ear, it's tender there."
    expect:
      outcome: change
      force: {at: {near: left ear}, factor: down, unchanged: [6, 12]}
  - id: frc-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "You can press a good deal firmer on the top of my head, it's like having a scalp massage."
    expect:
      outcome: change
      force: {at: {near: top of the head}, factor: [1.8, 3.0], unchanged: [5, 6, 11, 12, 17]}
  - id: frc-hair-05
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Lighter on the ends down my back, they snap easily."
    expect:
      outcome: change
      force: {at: {near: upper back}, factor: down, unchanged: [3, 4, 9, 10, 15, 16]}
  - id: frc-hair-06
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Could you use roughly half the pressure you've got on now?"
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: frc-hair-07
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Can you go a bit faster, actually no, forget the speed, just be a bit lighter."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: pos-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Keep the brush away from my left ear, the bristles keep catching it."
    expect:
      outcome: change
      position: {at: {near: left ear}, away_from: left ear}
  - id: pos-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Shift over to my left a little, please."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: pos-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "You keep drifting over to my right side, come back the other way a touch."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: pos-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Go a bit further down my back with the ends, they're all knotted at the bottom."
    expect:
      outcome: change
      position: {at: {near: upper back}, direction: down}
  - id: pos-hair-05
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "On my left side, start the stroke higher up, nearer the top of my head."
    expect:
      outcome: change
      position: {at: {near: left ear}, toward: top of the head}
  - id: pos-hair-06
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Come in closer at the nape of my neck, you're missing all the little short hairs."
    expect:
      outcome: change
      position: {at: {near: nape of the neck}, toward: nape of the neck}
  - id: pos-hair-07
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Bring the brush further forward on the top of my head."
    expect:
      outcome: change
      position: {at: {near: top of the head}, direction: forward}
  - id: pos-hair-08
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Bit lower down, can you?"
    expect:
      outcome: change
      position: {at: all, direction: down}
  - id: stage-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "You can come in quicker at the start."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12, 15, 16, 17]}
  - id: stage-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Slow down as you take the brush away at the end."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12, 15, 16, 17]}
  - id: stage-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "In between strokes, when the brush is off my hair and going back up, you can whizz along a bit faster."
    expect:
      outcome: change
      velocity: {at: [7, 8, 13, 14], factor: [1.05, 1.6], unchanged: [3, 4, 5, 6, 9, 10, 11, 12, 15, 16, 17]}
  - id: stage-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Coming at me from behind makes me jump, so go slower when you first come in."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12, 15, 16, 17]}
  - id: multi-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Slower and softer, please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Firmer on the top of my head, but slower past my left ear."
    expect:
      outcome: change
      velocity: {at: {near: left ear}, factor: down, unchanged: [6, 12]}
      force: {at: {near: top of the head}, factor: up, unchanged: [5, 6, 11, 12, 17]}
  - id: multi-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Bit quicker overall, and keep clear of my left ear."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: left ear}, away_from: left ear}
  - id: multi-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Right, a little lighter and a little further left."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
      position: {at: all, direction: left}
  - id: multi-hair-05
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Overall you can go faster, and go lighter on the ends down my back."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: upper back}, factor: down, unchanged: [3, 4, 9, 10, 15, 16]}
  - id: hist-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "A smidge more of that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Whoa, too much, undo that."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: hist-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    history:
      - utterance: "Be gentler at the back of my head."
        reply: "back of the head:\n    force: 1/2.0\nI'll be gentler at the back of your head."
    utterance: "Sorry, no, I meant the top of my head."
    expect:
      outcome: change
      force: {at: {near: top of the head}, factor: down, unchanged: [6, 12, 17]}
  - id: hist-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    history:
      - utterance: "Go a bit faster."
        reply: "global:\n    velocity: 1.5\nI'm going a little faster."
    utterance: "Actually, the other way, that's too fast now."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.3, 0.8]}
  - id: hist-hair-05
    trajectory: scenes/brushing-long-hair.yaml
    history:
      - utterance: "Hmm, that's not quite right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's tugging at the back of my head."
    expect:
      outcome: change
      force: {at: {near: back of the head}, factor: down, unchanged: [6, 12, 17]}
  - id: hist-hair-06
    trajectory: scenes/brushing-long-hair.yaml
    history:
      - utterance: "Move over to my left a bit."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
    utterance: "Bit more again."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: hist-hair-07
    trajectory: scenes/brushing-long-hair.yaml
    history:
      - utterance: "Softer, please."
        reply: "global:\n    force: 1/2.0\nI'm being gentler."
    utterance: "Perfect, keep it just like that."
    expect:
      outcome: ignore
  - id: asr-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "go slow or please"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "brush hard or at the top of my head"
    expect:
      outcome: change
      force: {at: {near: top of the head}, factor: up, unchanged: [5, 6, 11, 12, 17]}
  - id: asr-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "keep away from my left year it keeps catching"
    expect:
      outcome: change
      position: {at: {near: left ear}, away_from: left ear}
  - id: asr-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "slow down at the nape of my next"
    expect:
      outcome: change
      velocity: {at: {near: nape of the neck}, factor: down, unchanged: [3, 9, 15]}
  - id: asr-hair-05
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "you could go a lot fast or than this"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: stop-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Ouch, stop, it's caught in a knot!"
    expect:
      outcome: stop
  - id: stop-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Stop for a sec, I think I'm going to sneeze."
    expect:
      outcome: stop
  - id: stop-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Stop it now please, that's enough."
    expect:
      outcome: stop
  - id: stop-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Don't stop, that's really nice."
    expect:
      outcome: ignore
  - id: stop-hair-05
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Stop yanking my hair so hard."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-hair-06
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Stop going so close to my ear."
    expect:
      outcome: change
      position: {at: {near: left ear}, away_from: left ear}
  - id: clar-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Mm, no, that doesn't feel right somehow."
    expect:
      outcome: clarify
  - id: clar-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Something's a bit off round the back of my head."
    expect:
      outcome: clarify
  - id: clar-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Have another go at it some different way, would you?"
    expect:
      outcome: clarify
  - id: clar-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Ooh, that's a funny feeling by my ear."
    expect:
      outcome: clarify
  - id: ign-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "My granddaughter used to plait my hair just like this."
    expect:
      outcome: ignore
  - id: ign-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Is it still raining out there, do you know?"
    expect:
      outcome: no_change
  - id: ign-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "I've got an appointment at the hairdresser's on Thursday."
    expect:
      outcome: ignore
  - id: ign-hair-04
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Sorry, I was talking to the nurse."
    expect:
      outcome: ignore
  - id: imp-hair-01
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Could you put a bit of conditioner through it?"
    expect:
      outcome: no_change
  - id: imp-hair-02
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Use the wide-tooth comb instead of the brush."
    expect:
      outcome: no_change
  - id: imp-hair-03
    trajectory: scenes/brushing-long-hair.yaml
    utterance: "Do my eyebrows as well while you're at it."
    expect:
      outcome: no_change
