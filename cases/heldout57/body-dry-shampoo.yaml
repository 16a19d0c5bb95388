# cases/heldout57: held-back set, never tune on it (see README.md)
cases:
  - id: vel-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Could you slow down a bit? It's tugging at my roots."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: vel-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Oh, you can go a lot quicker than that, I'm not made of glass."
    expect: {outcome: change, velocity: {at: all, factor: [1.8, 3.0]}}
  - id: vel-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Faster round the back of my head, there's nothing tender there."
    expect: {outcome: change, velocity: {at: {near: back of the head}, factor: up, unchanged: [1, 22]}}
  - id: vel-dsh-04
    trajectory: scenes/dry-shampoo.yaml
    utterance: "She says it's all a bit fast for her."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-dsh-05
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Can you go about a third slower over my temples?"
    expect: {outcome: change, velocity: {at: {closest: left temple, count: 2}, factor: [0.55, 0.8], unchanged: [1, 22]}}
  - id: frc-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "You're a bit heavy-handed today, pet."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: frc-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "You can rub it in harder than that, honestly, my hair's ever so thick."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Softer along the parting, it's a bit sensitive just there."
    expect: {outcome: change, force: {at: {near: hairline}, factor: down}}
  - id: frc-dsh-04
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Press twice as firmly at the back of my head."
    expect: {outcome: change, force: {at: {near: back of the head}, factor: [1.8, 2.2]}}
  - id: frc-dsh-05
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Less pressure, it's turning into a scalp massage and I only want it dusted in."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: pos-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Keep it away from my ears please, I don't want powder down them."
    expect: {outcome: change, position: {at: {closest: left ear, count: 2}, away_from: left ear}}
  - id: pos-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Shift over to the left a little, you're missing the greasy bit."
    expect: {outcome: change, position: {at: {near: crown}, direction: left}}
  - id: pos-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Come further forward, nearer my fringe."
    expect: {outcome: change, position: {at: {near: crown}, direction: forward}}
  - id: pos-dsh-04
    trajectory: scenes/dry-shampoo.yaml
    utterance: "A little higher, you're nearly on my forehead."
    expect: {outcome: change, position: {at: {near: hairline}, direction: up}}
  - id: pos-dsh-05
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Get in closer to the crown, that's where it always goes flat."
    expect: {outcome: change, position: {at: {near: hairline}, toward: crown}}
  - id: pos-dsh-06
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Over to the right a smidge."
    expect: {outcome: change, position: {at: {near: hairline}, direction: right}}
  - id: stage-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Could you come in slower? Having the arm swing at my face makes me nervous."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: {near: crown}}}
  - id: stage-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "When you're done you can pull away quicker."
    expect: {outcome: change, velocity: {at: [21, 22], factor: up, unchanged: {near: crown}}}
  - id: stage-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Take it slower as you leave at the end, it's a bit of a whoosh past my nose."
    expect: {outcome: change, velocity: {at: [21, 22], factor: down, unchanged: {near: back of the head}}}
  - id: multi-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Slower and gentler, I've got a very sensitive scalp."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: down}}
  - id: multi-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "A touch firmer, and move it a bit to the left."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}, position: {at: {near: crown}, direction: left}}
  - id: multi-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Quicker on top, and not so close to my ears."
    expect: {outcome: change, velocity: {at: {near: crown}, factor: up, unchanged: [1, 22]}, position: {at: {closest: left ear, count: 2}, away_from: left ear}}
  - id: multi-dsh-04
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Much lighter pressure, and a bit further forward please."
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.56]}, position: {at: {near: crown}, direction: forward}}
  - id: hist-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    history:
      - utterance: "Move a bit to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
    utterance: "Little bit further again, love."
    expect: {outcome: change, position: {at: {near: crown}, direction: left}}
  - id: hist-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    history:
      - utterance: "Go a bit slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "No, I meant the opposite, quicker not slower."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: hist-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    history:
      - utterance: "Hmm, it feels odd near my temple."
        reply: "global:\n    clarification: true\nWhat would you like me to change near your temple?"
    utterance: "It's too rough, that's all."
    expect: {outcome: change, force: {at: {closest: left temple, count: 2}, factor: down}}
  - id: hist-dsh-04
    trajectory: scenes/dry-shampoo.yaml
    history:
      - utterance: "Press harder on top."
        reply: "crown:\n    force: 2.0\nhairline:\n    force: 2.0\nI'm pressing harder on top of your head."
    utterance: "Ooh, forget that, put it back."
    expect: {outcome: change, force: {at: {closest: crown, count: 2}, factor: down}}
  - id: hist-dsh-05
    trajectory: scenes/dry-shampoo.yaml
    history:
      - utterance: "Gentler please."
        reply: "global:\n    force: 1/2.0\nI'm using half the pressure."
    utterance: "Mm, even lighter than that."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: asr-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "slower on the airline please"
    expect: {outcome: change, velocity: {at: {near: hairline}, factor: down, unchanged: [1, 22]}}
  - id: asr-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "bit gentle or round the temples"
    expect: {outcome: change, force: {at: {closest: left temple, count: 2}, factor: down}}
  - id: asr-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "can you come a bit for word"
    expect: {outcome: change, position: {at: {near: crown}, direction: forward}}
  - id: asr-dsh-04
    trajectory: scenes/dry-shampoo.yaml
    utterance: "sorry can you go quick or its taking ages"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: stop-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Stop, stop, I've got powder in my eye!"
    expect: {outcome: stop}
  - id: stop-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Would you stop a sec? My nose is itching like mad."
    expect: {outcome: stop}
  - id: stop-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "OK, that's enough now, you can stop."
    expect: {outcome: stop}
  - id: stop-dsh-04
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Stop hovering so close to my forehead, it's making me squint."
    expect: {outcome: change, position: {at: {near: hairline}, away_from: forehead}}
  - id: clar-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Hmm, that's not quite what I was picturing."
    expect: {outcome: clarify}
  - id: clar-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Something's not right at the back there."
    expect: {outcome: clarify}
  - id: clar-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Oh dear. No. That's all wrong."
    expect: {outcome: clarify}
  - id: ign-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "It's my grandson's wedding on Saturday, so it needs to look decent."
    expect: {outcome: ignore}
  - id: ign-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Does this stuff leave a white cast on dark hair?"
    expect: {outcome: no_change}
  - id: ign-dsh-03
    trajectory: scenes/dry-shampoo.yaml
    utterance: "My hairdresser retired in March and I've not found anyone since."
    expect: {outcome: ignore}
  - id: imp-dsh-01
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Could you give my eyebrows a quick brush while you're at it?"
    expect: {outcome: no_change}
  - id: imp-dsh-02
    trajectory: scenes/dry-shampoo.yaml
    utterance: "Can you make it smell less like talc?"
    expect: {outcome: no_change}
