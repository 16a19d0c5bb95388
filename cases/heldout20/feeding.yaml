# cases/heldout20: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-starving-01
    trajectory: feeding
    utterance: "You can bring it a bit quicker, I'm starving."
    note: global or the trip to the mouth both fine
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: [1.05, 1.6]}
  - id: vel-feed-ages-02
    trajectory: feeding
    utterance: "Every spoonful takes ages to get here."
    note: complaint implying faster; global or the trip to the mouth both fine
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: up}
  - id: vel-feed-half-03
    trajectory: feeding
    utterance: "Go half as fast, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: frc-feed-lips-01
    trajectory: feeding
    utterance: "Not so hard against my lips with the spoon, pet."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scrape-02
    trajectory: feeding
    utterance: "Scrape the bowl a bit firmer, you're leaving half of it behind."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.05, 1.8], unchanged: {near: mouth}}
  - id: frc-feed-heavyhanded-03
    trajectory: feeding
    utterance: "You're a bit heavy-handed with that spoon."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down}
  - id: pos-feed-closer-01
    trajectory: feeding
    utterance: "Come a bit closer to my mouth, I can't quite reach."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-backoff-02
    trajectory: feeding
    utterance: "That's too close to my face, back off a little."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    trajectory: feeding
    utterance: "Could you hold the spoon a little higher? I'm having to duck my head to get it."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-trip-slow-01
    trajectory: feeding
    utterance: "Take the trip up from the bowl a bit more slowly, it keeps wobbling off."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: [0.6, 0.95], unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-away-quick-02
    trajectory: feeding
    utterance: "Once I've had the bite, you can whip the spoon away quicker."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: up, unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]}
  - id: multi-feed-slower-lips-01
    trajectory: feeding
    utterance: "Slower, and gentler when it touches my lips."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-faster-dig-02
    trajectory: feeding
    utterance: "Speed up a bit and dig into the bowl harder."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: hist-feed-more-01
    trajectory: feeding
    history:
      - utterance: "Go a little faster."
        reply: "global:\n    velocity: 1.5\nI'm going a little faster."
    utterance: "Bit more, love."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: hist-feed-undo-close-02
    trajectory: feeding
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Oh, that's too close now, undo that."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-03
    trajectory: feeding
    history:
      - utterance: "Hmm, I don't know about this."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's just coming at me too fast."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down}
  - id: hist-feed-normalspeed-04
    trajectory: feeding
    history:
      - utterance: "Slower, please."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Actually, put it back to the normal speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 2.2]}
  - id: asr-feed-mouse-01
    trajectory: feeding
    utterance: "bit closer to my mouse please"
    note: mouth misheard as mouse
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-fastor-02
    trajectory: feeding
    utterance: "can you go fast or I'm hungry"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-feed-tohard-03
    trajectory: feeding
    utterance: "you're pushing the spoon to hard on my lip"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: stop-feed-full-01
    trajectory: feeding
    utterance: "Stop now, I really couldn't eat another bite."
    expect:
      outcome: stop
  - id: stop-feed-notstop-rushing-02
    trajectory: feeding
    utterance: "Stop hurrying me, I've not finished chewing yet."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: stop-feed-cough-03
    trajectory: feeding
    utterance: "Please stop for a sec, I need to cough."
    expect:
      outcome: stop
  - id: clar-feed-notright-01
    trajectory: feeding
    utterance: "Ooh, no, that's not right."
    expect:
      outcome: clarify
  - id: clar-feed-awkward-02
    trajectory: feeding
    utterance: "It's all a bit awkward at my mouth."
    expect:
      outcome: clarify
  - id: ign-feed-soup-01
    trajectory: feeding
    utterance: "This soup's lovely, did you make it?"
    expect:
      outcome: no_change
  - id: ign-feed-match-02
    trajectory: feeding
    utterance: "Did you see the match last night?"
    expect:
      outcome: ignore
  - id: imp-feed-warm-01
    trajectory: feeding
    utterance: "Can you warm it up a bit? It's gone cold."
    expect:
      outcome: no_change
  - id: imp-feed-chin-02
    trajectory: feeding
    utterance: "Wipe my chin for me, would you?"
    expect:
      outcome: no_change
