# cases/heldout33: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: feeding. Bowl waypoints 3,4,10,11,17,18; mouth waypoints 7,14,21;
# carrying the spoon to the mouth: 5,6 / 12,13 / 19,20; back: 8,9 / 15,16 / 22,23.
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-feed-slow-eater-01
    trajectory: feeding
    utterance: "Sorry, I'm a slow eater, could you maybe take it all a little slower?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
  - id: vel-feed-soup-cold-02
    trajectory: feeding
    utterance: "Honey, at this rate my soup'll be cold before I get any, can you hurry it along?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-slow-mouth-03
    trajectory: feeding
    utterance: "Slow right down when you're near his mouth, he startles easily."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  # ---------------------------------------------------------------- force
  - id: frc-feed-lips-hard-01
    trajectory: feeding
    utterance: "Dinnae press the spoon intae ma lips sae hard."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scoop-30-02
    trajectory: feeding
    utterance: "Scoop force up thirty percent."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.2, 1.35], unchanged: {near: mouth}}
  - id: frc-feed-lips-more-03
    trajectory: feeding
    utterance: "Oh, you're barely touching my lips, sweetie, you can press a teeny bit more, I won't bite."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: [1.05, 1.8], unchanged: {near: bowl}}
  # ---------------------------------------------------------------- position
  - id: pos-feed-closer-mouth-01
    trajectory: feeding
    utterance: "Bring the spoon a little closer to her mouth, she can't quite reach it."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-not-close-face-02
    trajectory: feeding
    utterance: "Could you, er, not come quite so close to my face? It's a bit much."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-chin-03
    trajectory: feeding
    utterance: "Haud the spoon a wee bit higher at ma mooth, it's catchin' ma chin."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: pos-feed-dip-deeper-04
    trajectory: feeding
    utterance: "Dip deeper into the bowl."
    expect:
      outcome: change
      position: {at: {near: bowl}, direction: down}
  # ---------------------------------------------------------------- stage
  - id: stage-feed-carrying-slow-01
    trajectory: feeding
    utterance: "When you're carrying the spoon over to me, slow down some, I keep thinking it's gonna spill."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-way-back-quicker-02
    trajectory: feeding
    utterance: "And perhaps on the way back to the bowl you could go a bit quicker? There's no food on it then."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [3, 4, 10, 11, 17, 18]}
  # ---------------------------------------------------------------- multi
  - id: multi-feed-halve-less-mouth-01
    trajectory: feeding
    utterance: "Halve the speed, and less force at the mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-quicker-not-close-02
    trajectory: feeding
    utterance: "He'd like it quicker, and not so close to his mouth please."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: mouth}, away_from: mouth}
  # ---------------------------------------------------------------- history
  - id: hist-feed-bit-more-closer-01
    trajectory: feeding
    history:
      - utterance: "Come a little closer to my mouth."
        reply: "mouth:\n    attract: 1.5\nI'm coming a little closer to your mouth."
    utterance: "Mmm, a little bit more, I still have to lean."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: hist-feed-too-slow-now-02
    trajectory: feeding
    history:
      - utterance: "Slow doon."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Och, that's ower slow noo, a wee bit faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.9]}
  - id: hist-feed-undo-lips-03
    trajectory: feeding
    history:
      - utterance: "Could you be a little gentler with the spoon on my lips?"
        reply: "mouth:\n    force: 1/1.5\nI'm pressing a little more gently at your mouth."
    utterance: "Oh, no, sorry, I'd rather you put that back how it was."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: [1.15, 1.6], unchanged: {near: bowl}}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-feed-close-mouse-01
    trajectory: feeding
    utterance: "uh not quite so close to the mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-to-fast-02
    trajectory: feeding
    utterance: "the spoons going to fast"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-feed-slow-mouse-03
    trajectory: feeding
    utterance: "go slow when your near my mouse"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: asr-feed-softer-lips-04
    trajectory: feeding
    utterance: "little soft her on the lips"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: [0.5, 0.95], unchanged: {near: bowl}}
  # ---------------------------------------------------------------- stop
  - id: stop-feed-coughing-01
    trajectory: feeding
    utterance: "Stop, stop, he's coughing!"
    expect:
      outcome: stop
  - id: stop-feed-swallow-02
    trajectory: feeding
    utterance: "Oh, hold on, honey, please stop for a sec, I need to swallow."
    expect:
      outcome: stop
  - id: stop-feed-not-stop-approach-03
    trajectory: feeding
    utterance: "Stop approaching the mouth so closely."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  # ---------------------------------------------------------------- clarify
  - id: clar-feed-no-right-01
    trajectory: feeding
    utterance: "Och, naw, that's no' right at a'."
    expect:
      outcome: clarify
  - id: clar-feed-unhappy-mouth-02
    trajectory: feeding
    utterance: "She's not happy with how it's going near her mouth."
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- ignore
  - id: ign-feed-applesauce-01
    trajectory: feeding
    utterance: "Mmm, this applesauce is delicious, did you make it yourself?"
    expect:
      outcome: no_change
  - id: ign-feed-kettle-02
    trajectory: feeding
    utterance: "Oh dear, I think I've left the kettle on. Never mind."
    expect:
      outcome: ignore
  # ---------------------------------------------------------------- impossible
  - id: imp-feed-sugar-01
    trajectory: feeding
    utterance: "Could ye pit a wee bit o' sugar on it first?"
    expect:
      outcome: no_change
