# cases/heldout33: held-back set, never tune on it (see README.md)
cases:
  - id: vel-glove-quicker-01
    trajectory: scenes/glove-on.yaml
    utterance: "Could you go a little quicker? We'll be here all day."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-glove-slower-02
    trajectory: scenes/glove-on.yaml
    utterance: "Slow down, you're rushing me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-glove-knuckles-03
    trajectory: scenes/glove-on.yaml
    utterance: "Take it nice and slowly over my knuckles."
    expect:
      outcome: change
      velocity: {at: {near: right knuckles}, factor: down, unchanged: [1, 6]}
  - id: vel-glove-twice-04
    trajectory: scenes/glove-on.yaml
    utterance: "Go twice as fast as that, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.05]}
  - id: vel-glove-fingertips-05
    trajectory: scenes/glove-on.yaml
    utterance: "Can you slow down at the tips of my fingers, I can't feel them properly."
    expect:
      outcome: change
      velocity: {at: {near: right fingertips}, factor: down, unchanged: {near: right forearm}}
  - id: frc-glove-easeoff-01
    trajectory: scenes/glove-on.yaml
    utterance: "Ease off the pressure a bit."
    expect:
      outcome: change
      force: {at: all, factor: [0.55, 0.95]}
  - id: frc-glove-firmer-02
    trajectory: scenes/glove-on.yaml
    utterance: "You can grip a lot firmer than that, it keeps slipping off."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-glove-knuckles-03
    trajectory: scenes/glove-on.yaml
    utterance: "Gentler on my knuckles, they're arthritic."
    expect:
      outcome: change
      force: {at: {near: right knuckles}, factor: down, unchanged: {near: right forearm}}
  - id: frc-glove-wrist-04
    trajectory: scenes/glove-on.yaml
    utterance: "Press a touch harder round the wrist so it goes on properly."
    expect:
      outcome: change
      force: {at: {near: right wrist}, factor: [1.05, 1.7]}
  - id: frc-glove-fingertips-05
    trajectory: scenes/glove-on.yaml
    utterance: "That's much too rough on my fingertips."
    expect:
      outcome: change
      force: {at: {near: right fingertips}, factor: [0.33, 0.7], unchanged: {near: right forearm}}
  - id: pos-glove-thumb-away-01
    trajectory: scenes/glove-on.yaml
    utterance: "Keep a bit further away from my thumb, it's sore."
    expect:
      outcome: change
      position: {at: {near: right thumb}, away_from: right thumb}
  - id: pos-glove-thumb-toward-02
    trajectory: scenes/glove-on.yaml
    utterance: "Can you stay a bit closer to my thumb side?"
    expect:
      outcome: change
      position: {at: {near: right knuckles}, toward: right thumb}
  - id: pos-glove-up-arm-03
    trajectory: scenes/glove-on.yaml
    utterance: "Pull the cuff further up my arm."
    expect:
      outcome: change
      position: {at: {near: right forearm}, toward: right elbow}
  - id: pos-glove-down-04
    trajectory: scenes/glove-on.yaml
    utterance: "Work a bit further down towards my fingertips."
    expect:
      outcome: change
      position: {at: {near: right knuckles}, toward: right fingertips}
  - id: pos-glove-up-wrist-05
    trajectory: scenes/glove-on.yaml
    utterance: "Move up a little, nearer my wrist."
    expect:
      outcome: change
      position: {at: {near: right knuckles}, toward: right wrist}
  - id: pos-glove-wrist-away-06
    trajectory: scenes/glove-on.yaml
    utterance: "Keep away from my wrist, I've got a cannula in there."
    expect:
      outcome: change
      position: {at: {near: right wrist}, away_from: right wrist}
  - id: stage-glove-approach-01
    trajectory: scenes/glove-on.yaml
    utterance: "Come in a bit quicker at the start, it's that slow bit I can't stand."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11]}
  - id: stage-glove-retreat-02
    trajectory: scenes/glove-on.yaml
    utterance: "When you move away at the end, take it slower."
    expect:
      outcome: change
      velocity: {at: [12, 13], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11]}
  - id: stage-glove-retreat-03
    trajectory: scenes/glove-on.yaml
    utterance: "You can whizz off quicker once the glove's on."
    expect:
      outcome: change
      velocity: {at: [12, 13], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11]}
  - id: multi-glove-01
    trajectory: scenes/glove-on.yaml
    utterance: "Could you slow it down and be a wee bit gentler with me?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.55, 0.95]}
  - id: multi-glove-02
    trajectory: scenes/glove-on.yaml
    utterance: "Quicker getting here, but softer on my fingertips."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11]}
      force: {at: {near: right fingertips}, factor: down, unchanged: {near: right forearm}}
  - id: multi-glove-03
    trajectory: scenes/glove-on.yaml
    utterance: "Firmer on the cuff bit up my forearm, and slow down going over my thumb."
    expect:
      outcome: change
      force: {at: {near: right forearm}, factor: up, unchanged: {near: right fingertips}}
      velocity: {at: {near: right thumb}, factor: down, unchanged: {near: right forearm}}
  - id: hist-glove-more-01
    trajectory: scenes/glove-on.yaml
    history:
      - utterance: "Go a bit faster."
        reply: "global:\n    velocity: 1.5\nI'm going a little faster."
    utterance: "Go on then, a smidge more."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: hist-glove-meant-forearm-02
    trajectory: scenes/glove-on.yaml
    history:
      - utterance: "Go easy on my fingertips."
        reply: "right fingertips:\n    force: 1/2.0\nI'll go easy on your fingertips."
    utterance: "Sorry, not my fingertips, I meant my forearm."
    expect:
      outcome: change
      force: {at: {near: right forearm}, factor: down}
  - id: hist-glove-undo-03
    trajectory: scenes/glove-on.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Ooh, that's too much, put it back how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.8]}
  - id: hist-glove-answer-04
    trajectory: scenes/glove-on.yaml
    history:
      - utterance: "Hmm, that's not right at my wrist."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your wrist?"
    utterance: "It's going too fast there."
    expect:
      outcome: change
      velocity: {at: {near: right wrist}, factor: down, unchanged: [1, 13]}
  - id: hist-glove-other-way-05
    trajectory: scenes/glove-on.yaml
    history:
      - utterance: "Move a bit closer to my thumb."
        reply: "right thumb:\n    attract: 1.5\nI'm moving a little closer to your thumb."
    utterance: "No no, the other way, away from it."
    expect:
      outcome: change
      position: {at: {near: right knuckles}, away_from: right thumb}
  - id: asr-glove-faster-01
    trajectory: scenes/glove-on.yaml
    utterance: "can you go a bit fast or please"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.7]}
  - id: asr-glove-knuckles-02
    trajectory: scenes/glove-on.yaml
    utterance: "be more gentile round my knuckles"
    expect:
      outcome: change
      force: {at: {near: right knuckles}, factor: down, unchanged: {near: right forearm}}
  - id: asr-glove-wrist-03
    trajectory: scenes/glove-on.yaml
    utterance: "slow down round my risk please"
    expect:
      outcome: change
      velocity: {at: {near: right wrist}, factor: down, unchanged: [1, 13]}
  - id: asr-glove-thumb-04
    trajectory: scenes/glove-on.yaml
    utterance: "keep away from my thump"
    expect:
      outcome: change
      position: {at: {near: right thumb}, away_from: right thumb}
  - id: asr-glove-forearm-05
    trajectory: scenes/glove-on.yaml
    utterance: "press hard her up on my forearm"
    expect:
      outcome: change
      force: {at: {near: right forearm}, factor: up, unchanged: {near: right fingertips}}
  - id: stop-glove-01
    trajectory: scenes/glove-on.yaml
    utterance: "Stop! You're bending my finger back."
    expect:
      outcome: stop
  - id: stop-glove-02
    trajectory: scenes/glove-on.yaml
    utterance: "Stop, please, I need to sneeze."
    expect:
      outcome: stop
  - id: stop-glove-03
    trajectory: scenes/glove-on.yaml
    utterance: "Oh no, stop it, stop it."
    expect:
      outcome: stop
  - id: stop-glove-notstop-04
    trajectory: scenes/glove-on.yaml
    utterance: "Stop squeezing my knuckles so much."
    expect:
      outcome: change
      force: {at: {near: right knuckles}, factor: down, unchanged: {near: right forearm}}
  - id: clar-glove-01
    trajectory: scenes/glove-on.yaml
    utterance: "Ooh no, I'm not keen on that."
    expect:
      outcome: clarify
  - id: clar-glove-thumb-02
    trajectory: scenes/glove-on.yaml
    utterance: "Something's not right with my thumb."
    expect:
      outcome: clarify
  - id: clar-glove-03
    trajectory: scenes/glove-on.yaml
    utterance: "That's not how my carer does it."
    expect:
      outcome: clarify
  - id: ign-glove-01
    trajectory: scenes/glove-on.yaml
    utterance: "My granddaughter knitted these gloves for me."
    expect:
      outcome: ignore
  - id: ign-glove-02
    trajectory: scenes/glove-on.yaml
    utterance: "Did the weather man say the rain would clear up this afternoon?"
    expect:
      outcome: ignore
  - id: ign-glove-03
    trajectory: scenes/glove-on.yaml
    utterance: "I used to play the piano, you know, before my hands went."
    expect:
      outcome: ignore
  - id: imp-glove-warm-01
    trajectory: scenes/glove-on.yaml
    utterance: "Could you warm the glove up first? My hands are like ice."
    expect:
      outcome: no_change
  - id: imp-glove-ring-02
    trajectory: scenes/glove-on.yaml
    utterance: "Take my wedding ring off before you put it on."
    expect:
      outcome: no_change
