# cases/heldout58: held-back set, never tune on it (see README.md)
cases:
  - id: vel-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Could you speed it up a bit? I'm getting chilly sat here."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Whoa, you're going too fast for me, love."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Take it nice and slow round my fingers, they're still all puffy."
    expect:
      outcome: change
      velocity: {at: {near: right fingers}, factor: down, unchanged: {near: right upper arm}}
  - id: vel-cast-04
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Honestly, you can zip along much quicker than this, I won't break."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-cast-05
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Go slower over the elbow, it's still stiff from being in plaster."
    expect:
      outcome: change
      velocity: {at: {near: right elbow}, factor: down, unchanged: {near: right fingers}}
  - id: frc-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Put a bit more elbow grease into it, I don't feel clean."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Ow, my fingers are sore, be a bit gentler there."
    expect:
      outcome: change
      force: {at: {near: right fingers}, factor: down, unchanged: {near: right upper arm}}
  - id: frc-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "That's a bit rough all over, if I'm honest."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-cast-04
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "You can press a good deal firmer on my upper arm, it's not the bad bit."
    expect:
      outcome: change
      force: {at: {near: right upper arm}, factor: [1.7, 4.0], unchanged: {near: right fingers}}
  - id: pos-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Don't go so close to the cast, it mustn't get wet."
    expect:
      outcome: change
      position: {at: {near: cast}, away_from: cast}
  - id: pos-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Can you wash a bit higher up, nearer my shoulder?"
    expect:
      outcome: change
      position: {at: {near: right upper arm}, toward: right shoulder}
  - id: pos-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Get right down to the tips of my fingers, you're missing the ends."
    expect:
      outcome: change
      position: {at: {near: right fingers}, toward: right fingers}
  - id: pos-cast-04
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Can you come in closer to my elbow?"
    expect:
      outcome: change
      position: {at: {near: right elbow}, toward: right elbow}
  - id: pos-cast-05
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Don't go up as far as my shoulder, just the arm is fine."
    expect:
      outcome: change
      position: {at: {closest: right shoulder, count: 2}, away_from: right shoulder}
  - id: pos-cast-06
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Keep off my wrist, it's tender where the cast rubs."
    expect:
      outcome: change
      position: {at: {closest: right wrist, count: 2}, away_from: right wrist}
  - id: stage-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "No need to dawdle on the way over to me, hurry it up."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "When you pull away at the end, go slower, you made me jump last time."
    expect:
      outcome: change
      velocity: {at: [14, 15], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "You come down onto my hand a bit quick."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [5, 6, 9, 10, 11, 12]}
  - id: multi-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Slower and softer please, I'm feeling a bit delicate today."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Quicker getting to me, but ease off on my fingers."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
      force: {at: {near: right fingers}, factor: down, unchanged: {near: right upper arm}}
  - id: multi-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Firmer on my upper arm, and don't get so near the cast."
    expect:
      outcome: change
      force: {at: {near: right upper arm}, factor: up, unchanged: {near: right fingers}}
      position: {at: {near: cast}, away_from: cast}
  - id: multi-cast-04
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "A little faster, and come closer in to my elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: right elbow}, toward: right elbow}
  - id: hist-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Ooh, a smidgen more than that, pet."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: hist-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    history:
      - utterance: "Press harder on my elbow."
        reply: "right elbow:\n    force: 2.0\nI'm pressing harder on your elbow."
    utterance: "On second thoughts, put that back how you had it before."
    expect:
      outcome: change
      force: {at: {near: right elbow}, factor: [0.35, 0.75], unchanged: {near: right fingers}}
  - id: hist-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    history:
      - utterance: "Hmm, that's not nice on my fingers."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your fingers?"
    utterance: "You're scrubbing them too hard."
    expect:
      outcome: change
      force: {at: {near: right fingers}, factor: down, unchanged: {near: right upper arm}}
  - id: hist-cast-04
    trajectory: scenes/forearm-cast-wash.yaml
    history:
      - utterance: "Come closer to my elbow."
        reply: "right elbow:\n    attract: 2.0\nI'm moving closer to your elbow."
    utterance: "No, sorry, I meant my fingers."
    expect:
      outcome: change
      position: {at: {near: right fingers}, toward: right fingers}
  - id: hist-cast-05
    trajectory: scenes/forearm-cast-wash.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Crikey, that's overdoing it, back it off a little."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.95]}
  - id: asr-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "can you slow dumb a bit"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "be more jen tell on my fingers"
    expect:
      outcome: change
      force: {at: {near: right fingers}, factor: down, unchanged: {near: right upper arm}}
  - id: asr-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "press a bit hard her on the up her arm"
    expect:
      outcome: change
      force: {at: {near: right upper arm}, factor: [1.05, 1.8], unchanged: {near: right fingers}}
  - id: asr-cast-04
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "keep away from the cask it can't get wet"
    expect:
      outcome: change
      position: {at: {near: cast}, away_from: cast}
  - id: asr-cast-05
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "go fast or when your coming in"
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stop-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Stop! It's getting water in the cast!"
    expect:
      outcome: stop
  - id: stop-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Okay, can you stop now please, I need the loo."
    expect:
      outcome: stop
  - id: stop-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Oh stop, stop, that hurts."
    expect:
      outcome: stop
  - id: stop-cast-04
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Stop scrubbing so hard at my fingers."
    expect:
      outcome: change
      force: {at: {near: right fingers}, factor: down, unchanged: {near: right upper arm}}
  - id: clar-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Hmm, I don't really like that."
    expect:
      outcome: clarify
  - id: clar-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "There's something not right going on at my elbow."
    expect:
      outcome: clarify
  - id: clar-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "That feels a bit odd, that does."
    expect:
      outcome: clarify
  - id: ign-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "The nurse says this cast comes off in six weeks."
    expect:
      outcome: ignore
  - id: ign-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Were you watching the snooker on the telly last night?"
    expect:
      outcome: no_change
  - id: ign-cast-03
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "My daughter's bringing fish and chips round later."
    expect:
      outcome: ignore
  - id: imp-cast-01
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "Can you wash inside the cast as well? It itches like mad."
    expect:
      outcome: no_change
  - id: imp-cast-02
    trajectory: scenes/forearm-cast-wash.yaml
    utterance: "The water's freezing, warm it up a bit, would you?"
    expect:
      outcome: no_change
