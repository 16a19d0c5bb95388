# cases/heldout24: held-back set, never tune on it (see README.md)

cases:
  - id: vel-feed-hurry-01
    trajectory: feeding
    utterance: "Could you hurry it up a little? I'm starving."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-feed-ages-02
    trajectory: feeding
    utterance: "It's taking ages for each spoonful to get to me."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: up}
  - id: vel-feed-lips-03
    trajectory: feeding
    utterance: "Slow right down when the spoon's by my mouth, I need time to get my lips round it."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-lips-01
    trajectory: feeding
    utterance: "You keep jabbing the spoon against my lips, go softer."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    utterance: "Press down a bit firmer in the bowl, you're only getting half a spoonful."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: frc-feed-gums-03
    trajectory: feeding
    utterance: "Be gentle with the spoon, my gums are ever so sore."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down}
  - id: pos-feed-closer-01
    trajectory: feeding
    utterance: "Bring it a bit closer to my mouth, I have to lean right forward."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-face-02
    trajectory: feeding
    utterance: "Don't come so close to my face, you're making me go cross-eyed."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    trajectory: feeding
    utterance: "Can you hold the spoon a little higher when it reaches me?"
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-over-01
    trajectory: feeding
    utterance: "Go a bit quicker on the way over to me, it's the waiting that gets me."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: up, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-away-02
    trajectory: feeding
    utterance: "When you take the spoon away from my mouth afterwards you can go faster."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: up, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: multi-feed-01
    trajectory: feeding
    utterance: "Could you slow down a tad and bring it nearer my mouth?"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-02
    trajectory: feeding
    utterance: "Quicker please, and not so much force at my mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-03
    trajectory: feeding
    utterance: "Scoop slower and more gently, you're splashing it everywhere."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: hist-feed-still-01
    trajectory: feeding
    history:
      - utterance: "Go a bit faster, would you?"
        reply: "global:\n    velocity: 1.5\nI'll go a little faster."
    utterance: "Still a bit more, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: hist-feed-undo-02
    trajectory: feeding
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Hmm, undo that, it's too close now."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-03
    trajectory: feeding
    history:
      - utterance: "That's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Well, it's far too slow, I'll be here till teatime."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: hist-feed-meant-04
    trajectory: feeding
    history:
      - utterance: "Slow down in the bowl."
        reply: "bowl:\n    velocity: 1/2.0\nI'll go slower at the bowl."
    utterance: "Sorry, no, I meant slower at my mouth, not at the bowl."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down}
  - id: asr-feed-mouse-01
    trajectory: feeding
    utterance: "bring it closer to my mouse i can't reach"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-fastor-02
    trajectory: feeding
    utterance: "can you go fast or please i'm really hungry"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-feed-bull-03
    trajectory: feeding
    utterance: "slow down near the bull you're spilling it"
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: stop-feed-01
    trajectory: feeding
    utterance: "Stop, I need to cough."
    expect:
      outcome: stop
  - id: stop-feed-notstop-02
    trajectory: feeding
    utterance: "Hey, stop rushing me, I've not finished chewing this mouthful."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: stop-feed-notstop-03
    trajectory: feeding
    utterance: "I'll tell you when to stop, just keep going."
    expect:
      outcome: ignore
  - id: clar-feed-01
    trajectory: feeding
    utterance: "Oh dear, no, that's not how I like it."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    utterance: "Something's not right with how it comes to my mouth."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    utterance: "She always has her pudding after this, don't you, Joan?"
    expect:
      outcome: ignore
  - id: imp-feed-01
    trajectory: feeding
    utterance: "Can you blow on that spoonful first? It looks piping hot."
    expect:
      outcome: no_change
  - id: imp-feed-02
    trajectory: feeding
    utterance: "Can you put a pinch more salt in it?"
    expect:
      outcome: no_change
