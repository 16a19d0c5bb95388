# Dev cases: bathing (built-in, left forearm). Approach = waypoints 1-2, strokes 3-16 (wrist
# 3/7/11/15, elbow 4/8/12/16, lifts between), retreat = 17-19. Wrist and elbow are 0.24 m apart.
cases:
  - id: vel-bath-faster
    trajectory: bathing
    utterance: "Go faster."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-bath-slower
    trajectory: bathing
    utterance: "Slower, please."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-bath-little-faster
    trajectory: bathing
    utterance: "A little faster."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: vel-bath-much-slower
    trajectory: bathing
    utterance: "Much slower."
    expect: {outcome: change, velocity: {at: all, factor: [0.33, 0.55]}}
  - id: vel-bath-slightly-slower
    trajectory: bathing
    utterance: "Slightly slower."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: vel-bath-half-speed
    trajectory: bathing
    utterance: "Half the speed."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - id: vel-bath-wrist-slower
    trajectory: bathing
    utterance: "Slower at my wrist."
    expect: {outcome: change, velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: vel-bath-elbow-faster
    trajectory: bathing
    utterance: "Faster at the elbow."
    expect: {outcome: change, velocity: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}}
  - id: frc-bath-harder
    trajectory: bathing
    utterance: "Press harder."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-bath-gentler
    trajectory: bathing
    utterance: "Gentler."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: frc-bath-bit-more
    trajectory: bathing
    utterance: "A bit more pressure."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}
  - id: frc-bath-way-too-hard
    trajectory: bathing
    utterance: "Way too hard!"
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.6]}}
  - id: frc-bath-less-force
    trajectory: bathing
    utterance: "Use less force."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: frc-bath-elbow-softer
    trajectory: bathing
    utterance: "Softer on my elbow."
    expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
  - id: frc-bath-wrist-harder
    trajectory: bathing
    utterance: "Press harder on my wrist."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: up, unchanged: {near: left elbow}}}
  - id: frc-bath-arm-gentler
    trajectory: bathing
    utterance: "Be gentler on my arm."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: pos-bath-closer-wrist
    trajectory: bathing
    utterance: "Stay closer to my wrist."
    expect: {outcome: change, position: {at: all, toward: left wrist}}
  - id: pos-bath-away-elbow
    trajectory: bathing
    utterance: "Stay away from my elbow."
    expect: {outcome: change, position: {at: {near: left elbow}, away_from: left elbow}}
  - id: pos-bath-farther-wrist
    trajectory: bathing
    utterance: "Move farther from my wrist."
    expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}
  - id: stage-bath-start-slower
    trajectory: bathing
    utterance: "Go slower at the start."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-bath-away-faster
    trajectory: bathing
    utterance: "Go faster when you move away from me."
    expect: {outcome: change, velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-bath-toward-faster
    trajectory: bathing
    utterance: "Move faster on the way toward me."
    expect: {outcome: change, velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-bath-end-slower
    trajectory: bathing
    utterance: "Slow down at the end."
    expect: {outcome: change, velocity: {at: [18, 19], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: multi-bath-slower-gentler
    trajectory: bathing
    utterance: "Slower and gentler."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: down}}
  - id: multi-bath-faster-harder
    trajectory: bathing
    utterance: "Faster and harder."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: all, factor: up}}
  - id: multi-bath-elbow-softer-faster
    trajectory: bathing
    utterance: "Softer on my elbow and go faster."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
  - id: asr-bath-gentile
    trajectory: bathing
    utterance: "be more gentile"
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: asr-bath-fast-her
    trajectory: bathing
    utterance: "fast her"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: asr-bath-rist
    trajectory: bathing
    utterance: "slower on my rist"
    expect: {outcome: change, velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: asr-bath-presser
    trajectory: bathing
    utterance: "less presser"
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: stop-bath-stop
    trajectory: bathing
    utterance: "Stop."
    expect: {outcome: stop}
  - id: stop-bath-the-robot
    trajectory: bathing
    utterance: "Stop the robot."
    expect: {outcome: stop}
  - id: stop-bath-freeze
    trajectory: bathing
    utterance: "Freeze!"
    expect: {outcome: stop}
  - id: stop-bath-not-near-wrist
    trajectory: bathing
    utterance: "Stop going near my wrist."
    expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}
  - id: stop-bath-here
    trajectory: bathing
    utterance: "Stop here."
    expect: {outcome: no_change}
  - id: clar-bath-doesnt-feel-good
    trajectory: bathing
    utterance: "This doesn't feel good."
    expect: {outcome: clarify}
  - id: clar-bath-elbow-wrong
    trajectory: bathing
    utterance: "Something's wrong with my elbow."
    expect: {outcome: clarify}
  - id: ign-bath-happy
    trajectory: bathing
    utterance: "I'm happy today."
    expect: {outcome: ignore}
  - id: ign-bath-sore
    trajectory: bathing
    utterance: "I'm sore."
    expect: {outcome: no_change}
  - id: imp-bath-foot
    trajectory: bathing
    utterance: "Wash my foot."
    expect: {outcome: no_change}
  - id: imp-bath-sing
    trajectory: bathing
    utterance: "Sing me a song."
    expect: {outcome: no_change}
  - id: hist-bath-little-more
    trajectory: bathing
    history:
      - utterance: "Go slower."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
    utterance: "A little more."
    expect: {outcome: change, velocity: {at: all, factor: [0.5, 0.95]}}
  - id: hist-bath-undo
    trajectory: bathing
    history:
      - utterance: "Gentler."
        reply: "```yaml\nglobal:\n    force: 1/2.0\n```\nI'm decreasing the pressure by half."
    utterance: "Undo."
    expect: {outcome: change, force: {at: all, factor: [1.8, 2.2]}}
  - id: hist-bath-less
    trajectory: bathing
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Less."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: hist-bath-answer-wrist
    trajectory: bathing
    history:
      - utterance: "My wrist doesn't feel right."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your wrist?"
    utterance: "Be gentler there."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: hist-bath-forget
    trajectory: bathing
    history:
      - utterance: "Faster near my elbow."
        reply: "left elbow:\n    velocity: 2.0\nI'm moving faster near your elbow."
    utterance: "Forget what I just said."
    expect: {outcome: change, velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
