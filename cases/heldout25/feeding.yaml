# cases/heldout25: held-back set, never tune on it (see README.md)
# Built-in feeding scenario: bowl to mouth three times, slowly.
cases:
  # --- velocity -------------------------------------------------------------------------------
  - id: vel-feed-rushing-01
    trajectory: feeding
    utterance: "You're rushing me a bit, I've not finished chewing."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-feed-taking-ages-02
    trajectory: feeding
    utterance: "This is taking ages, could you speed it up?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-ease-up-mouth-03
    trajectory: feeding
    utterance: "Could you ease up on the speed when you're by my mouth?"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}

  # --- force ----------------------------------------------------------------------------------
  - id: frc-feed-lips-hard-01
    trajectory: feeding
    utterance: "The spoon's pressing on my bottom lip harder than it needs to."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-proper-spoonful-02
    trajectory: feeding
    utterance: "Press down into the bowl a bit more so you get a proper spoonful."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}

  # --- position -------------------------------------------------------------------------------
  - id: pos-feed-lean-forward-01
    trajectory: feeding
    utterance: "I have to lean right forward to reach the spoon, bring it closer to me."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-back-off-02
    trajectory: feeding
    utterance: "That's a bit too close to my face, back off a little."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-hold-higher-03
    trajectory: feeding
    utterance: "Could you bring it up an inch or so higher when you get to my face?"
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}

  # --- stage ----------------------------------------------------------------------------------
  - id: stage-feed-way-up-dribble-01
    trajectory: feeding
    utterance: "It's dribbling off the spoon, could you carry it up to me a little more slowly?"
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: [0.6, 0.95], unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-back-to-bowl-02
    trajectory: feeding
    utterance: "After I've taken the food off, you can go back to the bowl faster."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [6, 13, 20]}

  # --- several changes ------------------------------------------------------------------------
  - id: multi-feed-slower-nearer-01
    trajectory: feeding
    utterance: "Slower please, and bring the spoon nearer my mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-quicker-gentler-02
    trajectory: feeding
    utterance: "You can go quicker overall, but be gentler with the spoon at my mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-scoop-not-close-03
    trajectory: feeding
    utterance: "Scoop a bit more firmly and don't come quite so close to me."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up}
      position: {at: {near: mouth}, away_from: mouth}

  # --- history --------------------------------------------------------------------------------
  - id: hist-feed-undo-further-01
    trajectory: feeding
    history:
      - utterance: "Go further from my mouth."
        reply: "mouth:\n    attract: 1/2.0\nI'm moving further from your mouth."
    utterance: "Oh no, undo that, now I can't reach it."
    expect:
      outcome: change
      position: {at: {closest: mouth, count: 3}, toward: mouth}
  - id: hist-feed-even-less-02
    trajectory: feeding
    history:
      - utterance: "Press the spoon in less at my mouth."
        reply: "mouth:\n    force: 1/2.0\nI'm pressing less at your mouth."
    utterance: "Still too much, less again."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-answer-coming-quick-03
    trajectory: feeding
    history:
      - utterance: "Ugh, I don't like that."
        reply: "global:\n    clarification: true\nWhat don't you like about it?"
    utterance: "It's coming at me too quickly."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down}

  # --- speech-recognition damage --------------------------------------------------------------
  - id: asr-feed-mouse-01
    trajectory: feeding
    utterance: "come closer to my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-slowed-down-02
    trajectory: feeding
    utterance: "slowed down a bit"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-feed-ball-03
    trajectory: feeding
    utterance: "press harder into the ball"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}

  # --- stops and things that are not stops ----------------------------------------------------
  - id: stop-feed-full-up-01
    trajectory: feeding
    utterance: "That'll do, stop, I couldn't eat another bite."
    expect:
      outcome: stop
  - id: stop-feed-coughing-02
    trajectory: feeding
    utterance: "Wait, stop, I'm coughing."
    expect:
      outcome: stop
  - id: stop-feed-not-so-close-03
    trajectory: feeding
    utterance: "Stop coming so close to my mouth, I can manage."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: stop-feed-till-empty-04
    trajectory: feeding
    utterance: "Don't you stop till the bowl's empty, mind."
    expect:
      outcome: ignore

  # --- unclear --------------------------------------------------------------------------------
  - id: clar-feed-not-like-that-01
    trajectory: feeding
    utterance: "No, no, not like that."
    expect:
      outcome: clarify
  - id: clar-feed-funny-mouth-02
    trajectory: feeding
    utterance: "It feels funny around my mouth."
    expect:
      outcome: clarify

  # --- small talk -----------------------------------------------------------------------------
  - id: ign-feed-applesauce-01
    trajectory: feeding
    utterance: "Mmm, reminds me of my mum's stewed apples."
    expect:
      outcome: ignore

  # --- impossible -----------------------------------------------------------------------------
  - id: imp-feed-blow-on-it-01
    trajectory: feeding
    utterance: "Could you blow on it first? It's too hot."
    expect:
      outcome: no_change
  - id: imp-feed-wipe-chin-02
    trajectory: feeding
    utterance: "Wipe my chin between mouthfuls, please."
    expect:
      outcome: no_change
