# cases/dev5: held-back set, never tune on it (see README.md)

cases:
  - id: vel-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "A bit slower, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Can you get a move on? I'm getting cold sat here."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Go slower under my arm."
    expect:
      outcome: change
      velocity: {at: {near: right armpit}, factor: down, unchanged: [3, 4, 5, 6, 10, 11, 12, 13]}
  - id: vel-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "You can whip over my hand and wrist much quicker, they're nearly dry already."
    expect:
      outcome: change
      velocity: {at: [3, 4, 10, 11], factor: [1.8, 3.4], unchanged: [6, 7, 13, 14, 15, 16]}
  - id: vel-dry-05
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Twice as slow round the elbow, please."
    expect:
      outcome: change
      velocity: {at: {near: right elbow}, factor: [0.4, 0.6], unchanged: [3, 4, 10, 11, 15, 16]}
  - id: vel-dry-06
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "I'd rather you took your time, to be honest, there's no rush today."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: frc-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Press a bit firmer with the towel."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Bit rough, that."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Go easy on my elbow, I banged it on the door frame last week."
    expect:
      outcome: change
      force: {at: {near: right elbow}, factor: down, unchanged: [3, 4, 10, 11, 15, 16]}
  - id: frc-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Really pat it dry under my arm, you can press harder there."
    expect:
      outcome: change
      force: {at: {near: right armpit}, factor: up, unchanged: [3, 4, 5, 6, 10, 11, 12, 13]}
  - id: frc-dry-05
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "My skin's like tissue paper on the back of my hand, so feather-light there, please."
    expect:
      outcome: change
      force: {at: {near: right hand}, factor: [0.3, 0.6], unchanged: [6, 7, 13, 14, 15, 16]}
  - id: frc-dry-06
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Increase the pressure by about fifty percent."
    expect:
      outcome: change
      force: {at: all, factor: [1.45, 1.55]}
  - id: pos-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Not so far into my armpit, it tickles."
    expect:
      outcome: change
      position: {at: {near: right armpit}, away_from: right armpit}
  - id: pos-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Start a bit further up my arm, my hand's already dry."
    expect:
      outcome: change
      position: {at: {near: right hand}, toward: right wrist}
  - id: pos-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Get in a bit closer at the elbow, it's still damp in the crease."
    expect:
      outcome: change
      position: {at: {near: right elbow}, toward: right elbow}
  - id: pos-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "You're only skimming my shoulder, get right up onto it."
    expect:
      outcome: change
      position: {at: {near: right shoulder}, toward: right shoulder}
  - id: pos-dry-05
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Keep off the back of my hand, I've a cut on my knuckle."
    expect:
      outcome: change
      position: {at: {near: right hand}, away_from: right hand}
  - id: pos-dry-06
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "When you get up to the top of my arm, finish a bit lower down, I'm ticklish under there."
    expect:
      outcome: change
      position: {at: {near: right armpit}, away_from: right armpit}
  - id: pos-dry-07
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "A little higher on my forearm."
    expect:
      outcome: change
      position: {at: {near: right forearm}, toward: right elbow}
  - id: pos-dry-08
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Closer to my wrist, sorry, my elbow I mean."
    expect:
      outcome: change
      position: {at: {near: right elbow}, toward: right elbow}
  - id: stage-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Slow down on the way in, you startled me."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 15, 16]}
  - id: stage-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Once you've finished and you're going away, you can speed up."
    expect:
      outcome: change
      velocity: {at: [17, 18], factor: up, unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 15, 16]}
  - id: stage-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Between passes, when you go back down to my hand, that bit can be quicker."
    expect:
      outcome: change
      velocity: {at: [8, 9], factor: up, unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 15, 16]}
  - id: stage-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "When you're leaving at the end, go gently, slower I mean."
    expect:
      outcome: change
      velocity: {at: [17, 18], factor: down, unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 15, 16]}
  - id: multi-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Quicker and firmer, please."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Softer at the elbow, and slower in the armpit."
    expect:
      outcome: change
      velocity: {at: {near: right armpit}, factor: down, unchanged: [3, 4, 5, 6, 10, 11, 12, 13]}
      force: {at: {near: right elbow}, factor: down, unchanged: [3, 4, 10, 11, 15, 16]}
  - id: multi-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "A bit less pressure, and keep out of my armpit."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: right armpit}, away_from: right armpit}
  - id: multi-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Go twice as fast, but don't press any harder than you are."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: multi-dry-05
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Right, I'll tell you what, slow right down at my wrist because it's sore, and you can press a little harder everywhere else."
    expect:
      outcome: change
      velocity: {at: {near: right wrist}, factor: down, unchanged: [6, 7, 13, 14, 15, 16]}
      force: {at: [6, 7, 13, 14, 15, 16], factor: [1.05, 1.6]}
  - id: hist-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Even harder than that."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    history:
      - utterance: "Slower round my elbow."
        reply: "right elbow:\n    velocity: 1/2.0\nI'll slow down around your elbow."
    utterance: "Now do the same at my wrist."
    expect:
      outcome: change
      velocity: {at: {near: right wrist}, factor: down, unchanged: [6, 7, 13, 14, 15, 16]}
  - id: hist-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Ooh, that's a bit much, not quite that fast."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
  - id: hist-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    history:
      - utterance: "Ooh, I don't like that."
        reply: "global:\n    clarification: true\nWhat don't you like about it?"
    utterance: "It's too heavy on my forearm."
    expect:
      outcome: change
      force: {at: {near: right forearm}, factor: down, unchanged: [3, 7, 10, 14, 15, 16]}
  - id: hist-dry-05
    trajectory: scenes/towel-drying-right-arm.yaml
    history:
      - utterance: "Keep away from my armpit."
        reply: "right armpit:\n    attract: 1/2.0\nI'll keep away from your armpit."
    utterance: "Undo that, it was fine how it was."
    expect:
      outcome: change
      position: {at: [7, 14, 15], toward: right armpit}
  - id: hist-dry-06
    trajectory: scenes/towel-drying-right-arm.yaml
    history:
      - utterance: "A little faster."
        reply: "global:\n    velocity: 1.3\nI'm going a little faster."
    utterance: "Lovely, that's much better."
    expect:
      outcome: ignore
  - id: asr-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "press hard are please"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "slower at my risk please"
    expect:
      outcome: change
      velocity: {at: {near: right wrist}, factor: down, unchanged: [6, 7, 13, 14, 15, 16]}
  - id: asr-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "not so far in to my arm pit"
    expect:
      outcome: change
      position: {at: {near: right armpit}, away_from: right armpit}
  - id: asr-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "less pressure on my four arm"
    expect:
      outcome: change
      force: {at: {near: right forearm}, factor: down, unchanged: [3, 7, 10, 14, 15, 16]}
  - id: asr-dry-05
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "can you go a wee bit quick or please"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: stop-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Stop, I need the loo."
    expect:
      outcome: stop
  - id: stop-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Oh, stop, you've knocked my glasses off."
    expect:
      outcome: stop
  - id: stop-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Robot, stop, please."
    expect:
      outcome: stop
  - id: stop-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Stop rubbing so hard, it's making me sore."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-dry-05
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Stop dawdling on my forearm."
    expect:
      outcome: change
      velocity: {at: {near: right forearm}, factor: up, unchanged: [3, 7, 10, 14, 15, 16]}
  - id: stop-dry-06
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "I'll tell you when to stop."
    expect:
      outcome: ignore
  - id: clar-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "That's not how the carers do it."
    expect:
      outcome: clarify
  - id: clar-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Mm, my elbow doesn't like that."
    expect:
      outcome: clarify
  - id: clar-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Can you do something about that?"
    expect:
      outcome: clarify
  - id: clar-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Eh, it's a bit, I don't know, funny."
    expect:
      outcome: clarify
  - id: ign-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Ooh, lovely warm towel, this."
    expect:
      outcome: ignore
  - id: ign-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Has the doctor rung back yet?"
    expect:
      outcome: no_change
  - id: ign-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "I used to swim every morning, you know, right up until I was eighty."
    expect:
      outcome: ignore
  - id: ign-dry-04
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Yes, I'm fine, thank you, dear."
    expect:
      outcome: ignore
  - id: imp-dry-01
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Can you warm the towel up first?"
    expect:
      outcome: no_change
  - id: imp-dry-02
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Do my feet as well when you've finished."
    expect:
      outcome: no_change
  - id: imp-dry-03
    trajectory: scenes/towel-drying-right-arm.yaml
    utterance: "Put some talc under my arm after."
    expect:
      outcome: no_change
