# Held-back cases: bathing (built-in, left forearm) and bathing-right (mirrored, cases/scenes/).
# Bathing: approach = waypoints 1-2, strokes 3-16 (wrist 3/7/11/15, elbow 4/8/12/16, lifts between),
# retreat = 17-19. Wrist and elbow are 0.24 m apart, so one stays unchanged when the other is named.
cases:
  - id: vel-bath-pick-up-pace
    trajectory: bathing
    utterance: "Could you pick up the pace a little?"
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: vel-bath-crawling
    trajectory: bathing
    utterance: "You're crawling, go quicker."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-bath-take-it-easier
    trajectory: bathing
    utterance: "Take it easier on the speed, please."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-bath-way-too-fast
    trajectory: bathing
    utterance: "Way too fast for me."
    expect: {outcome: change, velocity: {at: all, factor: [0.33, 0.6]}}
  - id: vel-bath-twenty-percent
    trajectory: bathing
    utterance: "Go about twenty percent slower."
    expect: {outcome: change, velocity: {at: all, factor: [0.75, 0.85]}}
  - id: vel-bath-wrist-slowly
    trajectory: bathing
    utterance: "Move more slowly around my wrist."
    expect: {outcome: change, velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: vel-bath-elbow-speed-up
    trajectory: bathing
    utterance: "You can speed up near the elbow."
    expect: {outcome: change, velocity: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}}
  - id: frc-bath-scrub-bit-harder
    trajectory: bathing
    utterance: "Scrub a bit harder."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}
  - id: frc-bath-too-rough
    trajectory: bathing
    utterance: "Ow, that's too rough."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: frc-bath-lot-harder
    trajectory: bathing
    utterance: "Press a lot harder."
    expect: {outcome: change, force: {at: all, factor: [1.8, 3.0]}}
  - id: frc-bath-barely-feel
    trajectory: bathing
    utterance: "I can barely feel the cloth."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-bath-elbow-gentler
    trajectory: bathing
    utterance: "Be gentler over my elbow."
    expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
  - id: frc-bath-wrist-more
    trajectory: bathing
    utterance: "More pressure on the wrist, please."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: up, unchanged: {near: left elbow}}}
  - id: frc-bath-halve
    trajectory: bathing
    utterance: "Halve the pressure."
    expect: {outcome: change, force: {at: all, factor: [0.45, 0.55]}}
  - id: pos-bath-closer-elbow
    trajectory: bathing
    utterance: "Stay closer to my elbow."
    expect: {outcome: change, position: {at: all, toward: left elbow}}
  - id: pos-bath-keep-away-wrist
    trajectory: bathing
    utterance: "Keep away from my wrist a bit."
    expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}
  - id: pos-bath-not-so-close-elbow
    trajectory: bathing
    utterance: "Don't get so close to the elbow."
    expect: {outcome: change, position: {at: {near: left elbow}, away_from: left elbow}}
  - id: stage-bath-quicker-beginning
    trajectory: bathing
    utterance: "Move quicker at the beginning."
    expect: {outcome: change, velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-bath-slow-way-back
    trajectory: bathing
    utterance: "Slow down on the way back."
    expect: {outcome: change, velocity: {at: [18, 19], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-bath-coming-toward-slower
    trajectory: bathing
    utterance: "While you're coming toward me, go slower."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-bath-hurry-when-leaving
    trajectory: bathing
    utterance: "At the end, when you leave, you can hurry."
    expect: {outcome: change, velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: multi-bath-slower-softer
    trajectory: bathing
    utterance: "Slower and softer please."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: down}}
  - id: multi-bath-faster-not-as-hard
    trajectory: bathing
    utterance: "Faster, but don't push as hard."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: all, factor: down}}
  - id: multi-bath-wrist-gentle-quicker-overall
    trajectory: bathing
    utterance: "Gentle on my wrist and quicker overall."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: asr-bath-jen-tell
    trajectory: bathing
    utterance: "be more jen tell"
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: asr-bath-fast-or
    trajectory: bathing
    utterance: "go fast or please"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: asr-bath-risk
    trajectory: bathing
    utterance: "softer on my risk"
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: asr-bath-slow-her
    trajectory: bathing
    utterance: "slow her"
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: asr-bath-presher
    trajectory: bathing
    utterance: "less presher"
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: stop-bath-bang
    trajectory: bathing
    utterance: "Stop!"
    expect: {outcome: stop}
  - id: stop-bath-now
    trajectory: bathing
    utterance: "stop now"
    expect: {outcome: stop}
  - id: stop-bath-please
    trajectory: bathing
    utterance: "Please stop."
    expect: {outcome: stop}
  - id: stop-bath-not-going-near-elbow
    trajectory: bathing
    utterance: "Stop going near my elbow."
    expect: {outcome: change, position: {at: {near: left elbow}, away_from: left elbow}}
  - id: stop-bath-not-pressing-hard
    trajectory: bathing
    utterance: "Stop pressing so hard."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: clar-bath-not-right
    trajectory: bathing
    utterance: "This doesn't feel right."
    expect: {outcome: clarify}
  - id: clar-bath-wrist-weird
    trajectory: bathing
    utterance: "Something is weird about my wrist."
    expect: {outcome: clarify}
  - id: clar-bath-not-sure
    trajectory: bathing
    utterance: "Hmm, I'm not sure about this."
    expect: {outcome: clarify}
  - id: ign-bath-great-mood
    trajectory: bathing
    utterance: "I'm in a great mood today."
    expect: {outcome: ignore}
  - id: ign-bath-grandson
    trajectory: bathing
    utterance: "My grandson is visiting tomorrow."
    expect: {outcome: ignore}
  - id: imp-bath-knee
    trajectory: bathing
    utterance: "Wash my knee too."
    expect: {outcome: no_change}
  - id: imp-bath-warmer-water
    trajectory: bathing
    utterance: "Make the water warmer."
    expect: {outcome: no_change}
  - id: hist-bath-little-more-of-that
    trajectory: bathing
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
    utterance: "A little more of that."
    expect: {outcome: change, velocity: {at: all, factor: [0.5, 0.95]}}
  - id: hist-bath-undo-pressure
    trajectory: bathing
    history:
      - utterance: "Press harder."
        reply: "```yaml\nglobal:\n    force: 2.0\n```\nI'm pressing twice as hard."
    utterance: "Undo that."
    expect: {outcome: change, force: {at: all, factor: [0.45, 0.55]}}
  - id: hist-bath-other-way
    trajectory: bathing
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm moving twice as fast."
    utterance: "No, the other way."
    expect: {outcome: change, velocity: {at: all, factor: [0.3, 0.6]}}
  - id: hist-bath-answer-elbow
    trajectory: bathing
    history:
      - utterance: "My elbow feels strange."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
    utterance: "It's too hard there."
    expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}
  - id: hist-bath-bit-less
    trajectory: bathing
    history:
      - utterance: "Much more pressure."
        reply: "global:\n    force: 2.5\nI'm pressing a lot harder."
    utterance: "That's too much, a bit less."
    expect: {outcome: change, force: {at: all, factor: [0.5, 0.95]}}
  - id: vel-bathr-wrist-slow
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Slow down by the wrist."
    expect: {outcome: change, velocity: {at: {near: right wrist}, factor: down, unchanged: {near: right elbow}}}
  - id: frc-bathr-elbow-harder
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Harder on the elbow."
    expect: {outcome: change, force: {at: {near: right elbow}, factor: up, unchanged: {near: right wrist}}}
  - id: pos-bathr-wrist-space
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Give my wrist some space."
    expect: {outcome: change, position: {at: {near: right wrist}, away_from: right wrist}}
  - id: frc-bathr-touch-more
    trajectory: ../scenes/bathing-right.yaml
    utterance: "A touch more pressure overall."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.5]}}
  - id: multi-bathr-elbow-slow-soft
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Around my elbow, slower and lighter."
    expect: {outcome: change, velocity: {at: {near: right elbow}, factor: down, unchanged: {near: right wrist}}, force: {at: {near: right elbow}, factor: down, unchanged: {near: right wrist}}}
