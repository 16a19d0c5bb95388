# cases/heldout22: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-forever-01
    trajectory: feeding
    utterance: "You're taking forever, can you speed it up a little?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-feed-chewing-02
    trajectory: feeding
    utterance: "Slow down, I'm still chewing."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-feed-lord-03
    trajectory: feeding
    utterance: "Lord, that's slow. Much quicker, please."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-feed-nearmouth-04
    trajectory: feeding
    utterance: "Go really slowly as you get near my mouth."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scraping-01
    trajectory: feeding
    utterance: "You're scraping the bowl something awful, not so hard."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: frc-feed-lips-02
    trajectory: feeding
    utterance: "Don't push the spoon against my lips like that, softer."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-missing-03
    trajectory: feeding
    utterance: "Press down into the bowl a bit harder, you're missing most of it."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: pos-feed-cantreach-01
    trajectory: feeding
    utterance: "I can't reach it, bring it a bit nearer my mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-eyeout-02
    trajectory: feeding
    utterance: "Not so close to my face, you'll have my eye out!"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    trajectory: feeding
    utterance: "Could you hold the spoon a little higher, it's under my lip."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-downmyfront-01
    trajectory: feeding
    utterance: "Take it steady when you're bringing it up to me, I don't want it down my front."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-backtobowl-02
    trajectory: feeding
    utterance: "You can go back to the bowl quicker, it's only coming towards me that needs to be slow."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [6, 13, 20]}
  - id: multi-feed-further-01
    trajectory: feeding
    utterance: "Slower, and keep it a bit further from my mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: mouth}, away_from: mouth}
  - id: multi-feed-lips-02
    trajectory: feeding
    utterance: "A bit quicker overall, and gentler with the spoon at my lips."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-slowerstill-01
    trajectory: feeding
    history:
      - utterance: "Go a little slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Slower still, I'm in no rush."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-feed-putitback-02
    trajectory: feeding
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm bringing the spoon closer to your mouth."
    utterance: "Whoa, that's far too close now, put it back where it was."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-03
    trajectory: feeding
    history:
      - utterance: "I don't like how it's coming at me."
        reply: "global:\n    clarification: true\nWhat would you like me to change about how I come toward you?"
    utterance: "It's just too quick."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down}
  - id: hist-feed-firmeragain-04
    trajectory: feeding
    history:
      - utterance: "Be gentler in the bowl."
        reply: "bowl:\n    force: 1/2.0\nI'll scoop more gently."
    utterance: "Hmm, now it's not picking much up, a touch firmer again."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: asr-feed-mouse-01
    trajectory: feeding
    utterance: "could you come in closer to my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-soon-02
    trajectory: feeding
    utterance: "can you slow down the soon"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-feed-pressyour-03
    trajectory: feeding
    utterance: "less press your in the bowl please"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: stop-feed-cough-01
    trajectory: feeding
    utterance: "Stop, I'm going to cough."
    expect:
      outcome: stop
  - id: stop-feed-plenty-02
    trajectory: feeding
    utterance: "Can you stop please, I've had plenty."
    expect:
      outcome: stop
  - id: stop-feed-jabbing-03
    trajectory: feeding
    utterance: "Stop jabbing it at my mouth so fast."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: stop-feed-throat-04
    trajectory: feeding
    utterance: "Don't you stop on my account, I'm only clearing my throat."
    expect:
      outcome: ignore
  - id: clar-feed-allwrong-01
    trajectory: feeding
    utterance: "Oh dear, that's all wrong somehow."
    expect:
      outcome: clarify
  - id: clar-feed-mouth-02
    trajectory: feeding
    utterance: "My mouth doesn't feel right with that."
    expect:
      outcome: clarify
  - id: ign-feed-pudding-01
    trajectory: feeding
    utterance: "Mm, this rice pudding is delicious."
    expect:
      outcome: ignore
  - id: imp-feed-chin-01
    trajectory: feeding
    utterance: "Could you wipe my chin for me?"
    expect:
      outcome: no_change
