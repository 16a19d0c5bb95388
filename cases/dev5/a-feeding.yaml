# cases/dev5: held-back set, never tune on it (see README.md)
# writer A: built-in feeding scenario
cases:
  - id: vel-feed-husband-01
    trajectory: feeding
    utterance: "It's taking forever, you're slower than my husband and he's ninety."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-swallow-02
    trajectory: feeding
    utterance: "Slow down, I've not swallowed the last mouthful yet."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-feed-lips-03
    trajectory: feeding
    utterance: "Really slowly when you're right at my lips, please."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-jabbing-01
    trajectory: feeding
    utterance: "You're jabbing the spoon into my lips, softer."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scrape-02
    trajectory: feeding
    utterance: "Scrape the bowl a bit harder, you're leaving half of it behind."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.05, 1.8], unchanged: {near: mouth}}
  - id: pos-feed-reach-01
    trajectory: feeding
    utterance: "Bring it a bit nearer, I can't reach the spoon."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-comfort-02
    trajectory: feeding
    utterance: "Hold it further back from my face, it's too close for comfort."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    trajectory: feeding
    utterance: "Lift the spoon a little higher, I can't bend my neck down that far."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-spill-01
    trajectory: feeding
    utterance: "On the way up to my mouth, go a bit slower so nothing spills."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-backtobowl-02
    trajectory: feeding
    utterance: "You can go back to the bowl quicker; it's only coming towards me that wants to be slow."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [6, 13, 20]}
  - id: multi-feed-shove-01
    trajectory: feeding
    utterance: "Slower, and don't shove it at my mouth so hard."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-spoonful-02
    trajectory: feeding
    utterance: "A little quicker overall, and press down into the bowl more so I get a proper spoonful."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: hist-feed-tinybit-01
    trajectory: feeding
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Hmm, actually a tiny bit quicker than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: hist-feed-forget-02
    trajectory: feeding
    history:
      - utterance: "Come a bit closer to my mouth."
        reply: "mouth:\n    attract: 1.5\nI'm coming a little closer to your mouth."
    utterance: "Forget that, it was better before."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-03
    trajectory: feeding
    history:
      - utterance: "That's not how I like it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're going at it too fast, that's what."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-feed-mouse-01
    trajectory: feeding
    utterance: "not so close to my mouse please"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-fasther-02
    trajectory: feeding
    utterance: "can you go a bit fast her"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: stop-feed-cough-01
    trajectory: feeding
    utterance: "Wait, stop, I think I'm going to cough."
    expect:
      outcome: stop
  - id: stop-feed-fillup-02
    trajectory: feeding
    utterance: "Stop at the bowl a bit longer so it fills up properly."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: stop-feed-enough-03
    trajectory: feeding
    utterance: "I'll tell you when I've had enough."
    expect:
      outcome: ignore
  - id: clar-feed-howid-01
    trajectory: feeding
    utterance: "Hmm, that isn't quite how the nurse does it."
    expect:
      outcome: clarify
  - id: clar-feed-mouth-02
    trajectory: feeding
    utterance: "My mouth's not happy with that."
    expect:
      outcome: clarify
  - id: ign-feed-homemade-01
    trajectory: feeding
    utterance: "This apple sauce is lovely, is it homemade?"
    expect:
      outcome: ignore
  - id: imp-feed-cutup-01
    trajectory: feeding
    utterance: "Could you cut the bits up smaller for me?"
    expect:
      outcome: no_change
  - id: imp-feed-chin-02
    trajectory: feeding
    utterance: "Wipe my chin, would you, there's some dribbled down it."
    expect:
      outcome: no_change
