# Dev cases: feeding (built-in). Three cycles: bowl (3-4, 10-11, 17-18), lift (5, 12, 19),
# toward the mouth (6, 13, 20), at the mouth (7, 14, 21), back (8, 15, 22), home (23).
cases:
  - id: vel-feed-speed-up
    trajectory: feeding
    utterance: "Speed up."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-feed-go-slower
    trajectory: feeding
    utterance: "Go slower."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-feed-just-bit-faster
    trajectory: feeding
    utterance: "Just a bit faster."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: vel-feed-three-times
    trajectory: feeding
    utterance: "Three times as fast."
    expect: {outcome: change, velocity: {at: all, factor: [2.8, 3.0]}}
  - id: vel-feed-mouth-slower
    trajectory: feeding
    utterance: "Slow down near my mouth."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: vel-feed-bowl-faster
    trajectory: feeding
    utterance: "Faster near the bowl."
    expect: {outcome: change, velocity: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}}
  - id: vel-feed-fifty-percent
    trajectory: feeding
    utterance: "Go 50 percent faster."
    expect: {outcome: change, velocity: {at: all, factor: [1.4, 1.6]}}
  - id: frc-feed-mouth-gentle
    trajectory: feeding
    utterance: "Be gentle at my mouth."
    expect: {outcome: change, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: frc-feed-less-force
    trajectory: feeding
    utterance: "Less force."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: frc-feed-scoop-harder
    trajectory: feeding
    utterance: "Scoop harder in the bowl."
    expect: {outcome: change, force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}}
  - id: pos-feed-closer-mouth
    trajectory: feeding
    utterance: "Come closer to my mouth."
    expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}}
  - id: pos-feed-further-mouth
    trajectory: feeding
    utterance: "Go further from my mouth."
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: pos-feed-little-closer-face
    trajectory: feeding
    utterance: "A little closer to my face."
    expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}}
  - id: stage-feed-way-to-mouth
    trajectory: feeding
    utterance: "Go slower on the way to my mouth."
    expect: {outcome: change, velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}}
  - id: stage-feed-back-to-bowl
    trajectory: feeding
    utterance: "Faster on the way back to the bowl."
    expect: {outcome: change, velocity: {at: [8, 15], factor: up, unchanged: {near: bowl}}}
  - id: stage-feed-beginning-faster
    trajectory: feeding
    utterance: "Faster at the beginning."
    expect: {outcome: change, velocity: {at: [1, 2], factor: up, unchanged: {near: mouth}}}
  - id: multi-feed-quicker-gentler
    trajectory: feeding
    utterance: "Quicker and gentler."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: all, factor: down}}
  - id: multi-feed-mouth-slower-gentler
    trajectory: feeding
    utterance: "Slower and gentler near my mouth."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: asr-feed-fastar
    trajectory: feeding
    utterance: "go fastar"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: asr-feed-mouf
    trajectory: feeding
    utterance: "slow near my mouf"
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: asr-feed-slow-were
    trajectory: feeding
    utterance: "slow were"
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: stop-feed-it-now
    trajectory: feeding
    utterance: "Stop it now!"
    expect: {outcome: stop}
  - id: stop-feed-halt
    trajectory: feeding
    utterance: "Please halt."
    expect: {outcome: stop}
  - id: stop-feed-not-so-fast
    trajectory: feeding
    utterance: "Stop going so fast."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: clar-feed-mouth-strange
    trajectory: feeding
    utterance: "My mouth feels strange."
    expect: {outcome: clarify}
  - id: clar-feed-not-like-that
    trajectory: feeding
    utterance: "Hmm, not like that."
    expect: {outcome: clarify}
  - id: ign-feed-lovely-day
    trajectory: feeding
    utterance: "What a lovely day."
    expect: {outcome: ignore}
  - id: ign-feed-feel-fast
    trajectory: feeding
    utterance: "I feel fast right now."
    expect: {outcome: ignore}
  - id: imp-feed-water
    trajectory: feeding
    utterance: "Give me some water."
    expect: {outcome: no_change}
  - id: hist-feed-slightly-more
    trajectory: feeding
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Slightly more."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: hist-feed-undo-please
    trajectory: feeding
    history:
      - utterance: "Slow down near my mouth."
        reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."
    utterance: "Undo that please."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: up, unchanged: {near: bowl}}}
  - id: hist-feed-answer-mouth
    trajectory: feeding
    history:
      - utterance: "Something is off at my mouth."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your mouth?"
    utterance: "Slower there."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down}}
  - id: hist-feed-much-more
    trajectory: feeding
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Much more."
    expect: {outcome: change, velocity: {at: all, factor: [1.8, 3.0]}}
