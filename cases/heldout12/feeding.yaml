# cases/heldout12: held-back set, never tune on it (see README.md)
# Writer A, built-in feeding scenario (bowl -> mouth, three bites).
# Bowl waypoints 3 4 10 11 17 18; mouth 7 14 21; trip to the mouth 5 6 12 13 19 20;
# back to the bowl 8 9 15 16; final retreat 22 23; approach 1 2. Bowl and mouth ~0.6 m apart.
cases:
  # ---------------------------------------------------------------- speed
  - id: vel-feed-faster-02
    trajectory: feeding
    utterance: "You could hurry up a little, the soup'll go cold."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-feed-triple-03
    trajectory: feeding
    utterance: "Go three times as fast, honestly, this is painfully slow."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.7, 3.0]}
  - id: vel-feed-mouth-04
    trajectory: feeding
    utterance: "Slow right down as you get to my mouth."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: vel-feed-pct-06
    trajectory: feeding
    utterance: "Could you go about twenty percent slower?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.78, 0.86]}
  # ---------------------------------------------------------------- force
  - id: frc-feed-lip-01
    trajectory: feeding
    utterance: "You're pushing the spoon into my lips too hard, love."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    utterance: "You're scraping the bowl really hard, go gentler there."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  # ---------------------------------------------------------------- position
  - id: pos-feed-closer-01
    trajectory: feeding
    utterance: "I have to stretch for it, bring it nearer my mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-away-02
    trajectory: feeding
    utterance: "Keep it back from my face a bit, you're nearly up my nose."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-lower-03
    trajectory: feeding
    utterance: "Hold the spoon a touch lower when it's at my mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: down}
  - id: pos-feed-higher-04
    trajectory: feeding
    utterance: "Could you bring it up a bit higher, I can't quite reach it."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: pos-feed-bowl-05
    trajectory: feeding
    utterance: "Scoop deeper into the bowl, you're only getting a dribble."
    expect:
      outcome: change
      position: {at: {near: bowl}, toward: bowl}
  # ---------------------------------------------------------------- stages
  - id: stage-feed-tomouth-01
    trajectory: feeding
    utterance: "Go slower on the way up to my mouth, it's wobbling."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-return-02
    trajectory: feeding
    utterance: "After I've taken a bite you can go back to the bowl faster."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [5, 6, 12, 13, 19, 20]}
  - id: stage-feed-end-03
    trajectory: feeding
    utterance: "When we're all finished, take the spoon away nice and slowly."
    expect:
      outcome: change
      velocity: {at: [23], factor: down, unchanged: [3, 4, 6, 10, 11, 13, 17, 18, 20]}
  # ---------------------------------------------------------------- several changes
  - id: multi-feed-01
    trajectory: feeding
    utterance: "Slower, and come closer to my mouth as well."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-02
    trajectory: feeding
    utterance: "Quicker when you scoop but gentler on my lips."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  # ---------------------------------------------------------------- history
  - id: hist-feed-undo-02
    trajectory: feeding
    history:
      - utterance: "Bring the spoon closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm bringing the spoon closer to your mouth."
    utterance: "Oh no, put it back where it was, that's too close."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-03
    trajectory: feeding
    history:
      - utterance: "My lip doesn't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your mouth?"
    utterance: "Less of a push."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-meant-04
    trajectory: feeding
    history:
      - utterance: "Slow down near the bowl."
        reply: "bowl:\n    velocity: 1/2.0\nI'm slowing down near the bowl."
    utterance: "No, I meant by my mouth, not the bowl."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-feed-mouth-01
    trajectory: feeding
    utterance: "bring it in closer to my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-slow-02
    trajectory: feeding
    utterance: "slow dumb a bit with the spoon"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-feed-gentle-03
    trajectory: feeding
    utterance: "bit more jen tell near the mouse"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  # ---------------------------------------------------------------- stops and not-stops
  - id: stop-feed-01
    trajectory: feeding
    utterance: "Stop, I'm full up."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    utterance: "Stop, stop, it's gone down the wrong way."
    expect:
      outcome: stop
  - id: stop-feed-03
    trajectory: feeding
    utterance: "Could you stop for a moment, I need to swallow."
    expect:
      outcome: stop
  - id: stop-feed-notstop-04
    trajectory: feeding
    utterance: "You keep stopping a bit short of my mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: stop-feed-notstop-05
    trajectory: feeding
    utterance: "Don't stop now, I'm still a bit peckish."
    expect:
      outcome: no_change
  # ---------------------------------------------------------------- unclear
  - id: clar-feed-01
    trajectory: feeding
    utterance: "Hmm, no, that's not working for me."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    utterance: "Something's off with how it gets to my mouth."
    expect:
      outcome: clarify
  - id: clar-feed-03
    trajectory: feeding
    utterance: "Oh dear, that wasn't very nice."
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- small talk
  - id: ign-feed-01
    trajectory: feeding
    utterance: "This is the nicest porridge I've had in ages."
    expect:
      outcome: ignore
  # ---------------------------------------------------------------- impossible
  - id: imp-feed-01
    trajectory: feeding
    utterance: "Can you put a bit of sugar on it?"
    expect:
      outcome: no_change
