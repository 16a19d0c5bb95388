# cases/heldout12: held-back set, never tune on it (see README.md)
# Writer A, built-in bathing scenario (wipe the left forearm wrist -> elbow, four strokes).
# Contact waypoints: wrist 3 7 11 15, elbow 4 8 12 16; approach 1 2; between strokes
# 5 6 9 10 13 14; retreat 17 18 19. Wrist and elbow waypoints are ~0.25 m apart.
cases:
  # ---------------------------------------------------------------- speed
  - id: vel-bath-slower-01
    trajectory: bathing
    utterance: "Ooh, could you slow down a little, dear? It's all a bit quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-bath-faster-02
    trajectory: bathing
    utterance: "You can get a move on, I haven't got all day."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-bath-slower-03
    trajectory: bathing
    utterance: "Way too fast, you'll have me over!"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-bath-elbow-04
    trajectory: bathing
    utterance: "Take it slower round the elbow, it's a bit tender there."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: vel-bath-wrist-05
    trajectory: bathing
    utterance: "You could go a touch quicker over my wrist."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: [1.05, 1.6], unchanged: {near: left elbow}}
  # ---------------------------------------------------------------- force
  - id: frc-bath-softer-01
    trajectory: bathing
    utterance: "That's rubbing a bit hard, go softer with the flannel."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-bath-firmer-02
    trajectory: bathing
    utterance: "Put a bit more elbow grease into it, love, I'm not made of glass."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-elbow-03
    trajectory: bathing
    utterance: "Gently does it on my elbow, the skin's thin there."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-wrist-04
    trajectory: bathing
    utterance: "You can press a little harder on the wrist bit."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.05, 1.6], unchanged: {near: left elbow}}
  - id: frc-bath-lot-05
    trajectory: bathing
    utterance: "I can hardly feel that, you need to press a lot harder than that."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  # ---------------------------------------------------------------- position
  - id: pos-bath-elbow-01
    trajectory: bathing
    utterance: "Get right into the crease of my elbow, you keep missing it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-shoulder-02
    trajectory: bathing
    utterance: "Can you wash further up, towards my shoulder?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-wrist-03
    trajectory: bathing
    utterance: "Keep away from my wrist, I've got a little cut there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  # ---------------------------------------------------------------- stages
  - id: stage-bath-retreat-01
    trajectory: bathing
    utterance: "When you've finished, go back a bit slower, you made me jump last time."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-approach-02
    trajectory: bathing
    utterance: "Come towards me more slowly at the start, it's a bit startling."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-between-03
    trajectory: bathing
    utterance: "You can nip back to the start of my arm quicker in between the wipes."
    expect:
      outcome: change
      velocity: {at: [5, 6, 9, 10, 13, 14], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  # ---------------------------------------------------------------- several changes
  - id: multi-bath-01
    trajectory: bathing
    utterance: "Slower and a bit gentler, please, my skin's quite delicate these days."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-02
    trajectory: bathing
    utterance: "Go a bit quicker overall, but softer on my elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  # ---------------------------------------------------------------- history
  - id: hist-bath-undo-02
    trajectory: bathing
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "No, that's too much, go back to how it was before."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.6]}
  - id: hist-bath-meant-03
    trajectory: bathing
    history:
      - utterance: "Be gentler on my wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "Sorry, not the wrist, I meant the elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: hist-bath-answer-04
    trajectory: bathing
    history:
      - utterance: "My elbow doesn't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your elbow?"
    utterance: "Just be softer there."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-bath-gentle-01
    trajectory: bathing
    utterance: "be more jen tell on my risk please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-faster-02
    trajectory: bathing
    utterance: "can you go a bit fast or I'm getting cold"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  # ---------------------------------------------------------------- stops and not-stops
  - id: stop-bath-01
    trajectory: bathing
    utterance: "Stop! That's hurting me."
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    utterance: "Okay, okay, stop now please, I've had enough."
    expect:
      outcome: stop
  - id: stop-bath-03
    trajectory: bathing
    utterance: "Hang on, hang on, stop a second."
    expect:
      outcome: stop
  - id: stop-bath-notstop-04
    trajectory: bathing
    utterance: "Stop scrubbing like you're cleaning a pan, it's my arm."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-bath-notstop-05
    trajectory: bathing
    utterance: "No need to stop, you're doing fine."
    expect:
      outcome: no_change
  # ---------------------------------------------------------------- unclear
  - id: clar-bath-01
    trajectory: bathing
    utterance: "Hmm, I don't think I like that."
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    utterance: "That feels peculiar round my elbow."
    expect:
      outcome: clarify
  - id: clar-bath-03
    trajectory: bathing
    utterance: "Oh, no, that's not how the nurse does it."
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- small talk
  - id: ign-bath-01
    trajectory: bathing
    utterance: "My daughter's coming round at four, she'll bring biscuits."
    expect:
      outcome: ignore
  # ---------------------------------------------------------------- impossible
  - id: imp-bath-01
    trajectory: bathing
    utterance: "Could you put a bit more soap on the cloth?"
    expect:
      outcome: no_change
