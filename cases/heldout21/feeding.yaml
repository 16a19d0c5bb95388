# cases/heldout21: held-back set, never tune on it (see README.md)

cases:
  - id: vel-feed-bit-01
    trajectory: feeding
    utterance: "Could you speed up a little? I'm ever so hungry."
    expect:
      outcome: change
      velocity: {at: "all", factor: [1.05, 1.6]}
  - id: vel-feed-lot-02
    trajectory: feeding
    utterance: "This is painfully slow, you can go loads faster."
    expect:
      outcome: change
      velocity: {at: "all", factor: [1.8, 3.0]}
  - id: vel-feed-pct-03
    trajectory: feeding
    utterance: "Can you go about thirty percent quicker?"
    expect:
      outcome: change
      velocity: {at: "all", factor: [1.25, 1.35]}
  - id: vel-feed-mouth-04
    trajectory: feeding
    utterance: "Go slower once you're at my mouth, I need time to take the food."
    expect:
      outcome: change
      velocity: {at: {near: "mouth"}, factor: "down", unchanged: {near: "bowl"}}
  - id: frc-feed-mouth-01
    trajectory: feeding
    utterance: "Don't shove the spoon in so hard."
    expect:
      outcome: change
      force: {at: {near: "mouth"}, factor: "down", unchanged: {near: "bowl"}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    utterance: "Scrape the bottom of the bowl a bit harder, you're leaving half of it behind."
    expect:
      outcome: change
      force: {at: {near: "bowl"}, factor: [1.05, 1.6], unchanged: {near: "mouth"}}
  - id: pos-feed-closer-01
    trajectory: feeding
    utterance: "Bring the spoon in a little closer, I can't quite reach it."
    expect:
      outcome: change
      position: {at: {near: "mouth"}, toward: "mouth"}
  - id: pos-feed-away-02
    trajectory: feeding
    utterance: "You're coming a bit close to my face with that spoon, back off a touch."
    expect:
      outcome: change
      position: {at: {near: "mouth"}, away_from: "mouth"}
  - id: pos-feed-up-03
    trajectory: feeding
    utterance: "I'm sitting up straighter now, can you hold the spoon a bit higher?"
    expect:
      outcome: change
      position: {at: {near: "mouth"}, direction: "up"}
  - id: stage-feed-toward-01
    trajectory: feeding
    utterance: "Slow down while you're bringing the spoon up to me."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: "down", unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-back-02
    trajectory: feeding
    utterance: "On the way back to the bowl you can go a lot quicker."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: [1.8, 3.0], unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]}
  - id: stage-feed-end-03
    trajectory: feeding
    utterance: "Once I've finished, go back to where you started nice and quick."
    expect:
      outcome: change
      velocity: {at: [23], factor: "up", unchanged: [7, 14, 21]}
  - id: multi-feed-01
    trajectory: feeding
    utterance: "Quicker, and bring it a touch nearer my mouth."
    expect:
      outcome: change
      velocity: {at: "all", factor: "up"}
      position: {at: {near: "mouth"}, toward: "mouth"}
  - id: multi-feed-02
    trajectory: feeding
    utterance: "Less force when the spoon touches my lips, and a bit faster everywhere."
    expect:
      outcome: change
      velocity: {at: "all", factor: [1.05, 1.6]}
      force: {at: {near: "mouth"}, factor: "down", unchanged: {near: "bowl"}}
  - id: multi-feed-03
    trajectory: feeding
    utterance: "Go faster on the way back and press down into the bowl a bit more."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: "up", unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]}
      force: {at: {near: "bowl"}, factor: [1.05, 1.6], unchanged: {near: "mouth"}}
  - id: hist-feed-more-01
    trajectory: feeding
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Ooh yes, even quicker than that."
    expect:
      outcome: change
      velocity: {at: "all", factor: "up"}
  - id: hist-feed-undo-02
    trajectory: feeding
    history:
      - utterance: "Slow down near my mouth."
        reply: "mouth:\n    velocity: 1/2.0\nI'll go slower near your mouth."
    utterance: "Forget that last one, it was fine as it was."
    expect:
      outcome: change
      velocity: {at: {near: "mouth"}, factor: [1.3, 2.1], unchanged: {near: "bowl"}}
  - id: hist-feed-clar-03
    trajectory: feeding
    history:
      - utterance: "That's not how I like it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's too slow, I'm starving."
    expect:
      outcome: change
      velocity: {at: "all", factor: "up"}
  - id: hist-feed-other-04
    trajectory: feeding
    history:
      - utterance: "Bring the spoon closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm bringing the spoon closer to your mouth."
    utterance: "No, the other way, you're practically up my nose."
    expect:
      outcome: change
      position: {at: {near: "mouth"}, away_from: "mouth"}
  - id: asr-feed-01
    trajectory: feeding
    utterance: "slow down near my mouse please"
    expect:
      outcome: change
      velocity: {at: {near: "mouth"}, factor: "down", unchanged: {near: "bowl"}}
  - id: asr-feed-02
    trajectory: feeding
    utterance: "a bit fast or if you can"
    expect:
      outcome: change
      velocity: {at: "all", factor: [1.05, 1.6]}
  - id: asr-feed-03
    trajectory: feeding
    utterance: "don't scrape the bowel so hard"
    expect:
      outcome: change
      force: {at: {near: "bowl"}, factor: "down", unchanged: {near: "mouth"}}
  - id: stop-feed-01
    trajectory: feeding
    utterance: "Stop, stop, I'm full up now."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    utterance: "Stop rushing me, love, I've not finished chewing this mouthful!"
    expect:
      outcome: change
      velocity: {at: "all", factor: "down"}
  - id: stop-feed-03
    trajectory: feeding
    utterance: "Wait, stop, I've dropped my napkin."
    expect:
      outcome: stop
  - id: clar-feed-01
    trajectory: feeding
    utterance: "Hmm, something's not quite right there."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    utterance: "I don't like what it's doing at my mouth."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    utterance: "This is lovely soup, is it leek and potato?"
    expect:
      outcome: no_change
  - id: imp-feed-01
    trajectory: feeding
    utterance: "Could you blow on it first? It's a bit hot."
    expect:
      outcome: no_change
