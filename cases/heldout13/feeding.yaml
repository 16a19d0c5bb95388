# cases/heldout13: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-01
    trajectory: feeding
    utterance: "You're ever so slow, can you speed it up a bit?"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.05, 1.6]}
  - id: vel-feed-02
    trajectory: feeding
    utterance: "Slower, I can't keep up with the spoon."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: vel-feed-03
    trajectory: feeding
    utterance: "Three times quicker, if you can."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [2.8, 3.1]}
  - id: frc-feed-01
    trajectory: feeding
    utterance: "You're pressing the spoon into my lips too hard."
    expect:
      outcome: change
      force: {"at": {"near": "mouth"}, "factor": "down", "unchanged": {"near": "bowl"}}
  - id: frc-feed-02
    trajectory: feeding
    utterance: "Scrape the bottom of the bowl a bit harder, you're leaving loads."
    expect:
      outcome: change
      force: {"at": {"near": "bowl"}, "factor": [1.05, 1.6], "unchanged": {"near": "mouth"}}
  - id: pos-feed-01
    trajectory: feeding
    utterance: "Bring it a bit closer to my mouth, I'm having to stretch."
    expect:
      outcome: change
      position: {"at": {"near": "mouth"}, "toward": "mouth"}
  - id: pos-feed-02
    trajectory: feeding
    utterance: "You're coming too close to my face, back off."
    expect:
      outcome: change
      position: {"at": {"near": "mouth"}, "away_from": "mouth"}
  - id: stage-feed-01
    trajectory: feeding
    utterance: "Slow down when you're bringing the spoon up to me."
    expect:
      outcome: change
      velocity: {"at": [6, 13, 20], "factor": "down", "unchanged": [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-02
    trajectory: feeding
    utterance: "You can go quicker going back down to the bowl."
    expect:
      outcome: change
      velocity: {"at": [8, 15], "factor": "up", "unchanged": [3, 4, 7, 10, 11, 14, 17, 18, 21]}
  - id: multi-feed-01
    trajectory: feeding
    utterance: "Slow down a lot and be gentler with the spoon."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [0.33, 0.56]}
      force: {"at": "all", "factor": "down"}
  - id: multi-feed-02
    trajectory: feeding
    utterance: "Come a little nearer my mouth and take it slower there."
    expect:
      outcome: change
      position: {"at": {"near": "mouth"}, "toward": "mouth"}
      velocity: {"at": {"near": "mouth"}, "factor": "down", "unchanged": {"near": "bowl"}}
  - id: hist-feed-01
    trajectory: feeding
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Just a tad more, go on."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.05, 1.8]}
  - id: hist-feed-02
    trajectory: feeding
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "No, that's too close, go back where you were."
    expect:
      outcome: change
      position: {"at": {"near": "mouth"}, "away_from": "mouth"}
  - id: hist-feed-03
    trajectory: feeding
    history:
      - utterance: "Less pressure at the bowl."
        reply: "bowl:\n    force: 1/2.0\nI'm using less pressure in the bowl."
    utterance: "Even less than that."
    expect:
      outcome: change
      force: {"at": {"near": "bowl"}, "factor": "down", "unchanged": {"near": "mouth"}}
  - id: asr-feed-01
    trajectory: feeding
    utterance: "you're too near my mouse"
    expect:
      outcome: change
      position: {"at": {"near": "mouth"}, "away_from": "mouth"}
  - id: asr-feed-02
    trajectory: feeding
    utterance: "could you go slow or with the spoon"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: stop-feed-01
    trajectory: feeding
    utterance: "Stop now, I'm stuffed."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    utterance: "Can you stop please, I need to cough."
    expect:
      outcome: stop
  - id: stop-feed-03
    trajectory: feeding
    utterance: "Stop it now, please."
    expect:
      outcome: stop
  - id: stop-feed-04
    trajectory: feeding
    utterance: "Stop rushing the spoon up at me."
    expect:
      outcome: change
      velocity: {"at": [6, 13, 20], "factor": "down"}
  - id: clar-feed-01
    trajectory: feeding
    utterance: "Hmm, that's not how I like it."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    utterance: "Something's not right with the spoon."
    expect:
      outcome: clarify
  - id: clar-feed-03
    trajectory: feeding
    utterance: "It's awkward at my mouth."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    utterance: "This applesauce is lovely, is it homemade?"
    expect:
      outcome: ignore
  - id: imp-feed-01
    trajectory: feeding
    utterance: "Can I have a bigger spoonful?"
    expect:
      outcome: no_change
