# Held-back cases: feeding (built-in). Three cycles: bowl (3-4, 10-11, 17-18), lift (5, 12, 19),
# toward the mouth (6, 13, 20), at the mouth (7, 14, 21), back (8, 15, 22), and home (23).
# Speeds are low (0.01-0.02 m/s), so even x3 stays under the 0.1 m/s cap.
cases:
  - id: vel-feed-hungry
    trajectory: feeding
    utterance: "Hurry up a bit, I'm hungry."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: vel-feed-twice
    trajectory: feeding
    utterance: "Move twice as fast."
    expect: {outcome: change, velocity: {at: all, factor: [1.9, 2.1]}}
  - id: vel-feed-lot-quicker
    trajectory: feeding
    utterance: "You can go a lot quicker."
    expect: {outcome: change, velocity: {at: all, factor: [1.8, 3.0]}}
  - id: vel-feed-slow-at-mouth
    trajectory: feeding
    utterance: "Slow down when you get to my mouth."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: vel-feed-faster-bowl
    trajectory: feeding
    utterance: "Go faster around the bowl."
    expect: {outcome: change, velocity: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}}
  - id: vel-feed-third
    trajectory: feeding
    utterance: "Reduce the speed by a third."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.72]}}
  - id: frc-feed-spoon-gentler
    trajectory: feeding
    utterance: "Gentler with the spoon at my mouth."
    expect: {outcome: change, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: frc-feed-press-bowl
    trajectory: feeding
    utterance: "Press into the bowl harder."
    expect: {outcome: change, force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}}
  - id: pos-feed-spoon-closer
    trajectory: feeding
    utterance: "Bring the spoon closer to my mouth."
    expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}}
  - id: pos-feed-too-close-face
    trajectory: feeding
    utterance: "You're too close to my face."
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: pos-feed-nearer-lips
    trajectory: feeding
    utterance: "Come a little nearer to my lips."
    expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}}
  - id: stage-feed-bring-to-me
    trajectory: feeding
    utterance: "Slow down as you bring it to me."
    expect: {outcome: change, velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}}
  - id: stage-feed-back-from-mouth
    trajectory: feeding
    utterance: "Go faster on the way back from my mouth."
    expect: {outcome: change, velocity: {at: [8, 15, 22], factor: up, unchanged: {near: bowl}}}
  - id: stage-feed-very-end
    trajectory: feeding
    utterance: "At the very end, slow down."
    expect: {outcome: change, velocity: {at: [23], factor: down, unchanged: {near: bowl}}}
  - id: multi-feed-faster-gentler
    trajectory: feeding
    utterance: "Faster and more gently."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: all, factor: down}}
  - id: multi-feed-mouth-slow-bowl-soft
    trajectory: feeding
    utterance: "Slow down near my mouth and press less in the bowl."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}, force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}}
  - id: asr-feed-fast-or
    trajectory: feeding
    utterance: "can you go a little fast or"
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: asr-feed-mouse
    trajectory: feeding
    utterance: "slower near my mouse"
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: asr-feed-bole
    trajectory: feeding
    utterance: "faster at the bole"
    expect: {outcome: change, velocity: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}}
  - id: stop-feed-stop-stop
    trajectory: feeding
    utterance: "Stop, stop!"
    expect: {outcome: stop}
  - id: stop-feed-wait-stop
    trajectory: feeding
    utterance: "Wait, stop."
    expect: {outcome: stop}
  - id: stop-feed-not-coming-close
    trajectory: feeding
    utterance: "Stop coming so close to my mouth."
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: clar-feed-mouth-off
    trajectory: feeding
    utterance: "Something feels off at my mouth."
    expect: {outcome: clarify}
  - id: clar-feed-not-comfortable
    trajectory: feeding
    utterance: "I'm not comfortable."
    expect: {outcome: clarify}
  - id: ign-feed-soup
    trajectory: feeding
    utterance: "This soup tastes nice."
    expect: {outcome: ignore}
  - id: ign-feed-nurse
    trajectory: feeding
    utterance: "Tell the nurse I said hi."
    expect: {outcome: no_change}
  - id: imp-feed-salt
    trajectory: feeding
    utterance: "Add some salt."
    expect: {outcome: no_change}
  - id: hist-feed-more-bang
    trajectory: feeding
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm moving twice as fast."
    utterance: "More!"
    expect: {outcome: change, velocity: {at: all, factor: [1.2, 3.0]}}
  - id: hist-feed-undo-mouth
    trajectory: feeding
    history:
      - utterance: "Slower near my mouth."
        reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."
    utterance: "Never mind, undo it."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: up, unchanged: {near: bowl}}}
  - id: hist-feed-answer-speed
    trajectory: feeding
    history:
      - utterance: "That's not great."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "The speed, go slower."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: hist-feed-reduce-slightly
    trajectory: feeding
    history:
      - utterance: "Press harder in the bowl."
        reply: "bowl:\n    force: 2.0\nI'm pressing harder in the bowl."
    utterance: "Reduce that slightly."
    expect: {outcome: change, force: {at: {near: bowl}, factor: [0.6, 0.95], unchanged: {near: mouth}}}
