# cases/heldout43: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-whole-lot-01
    trajectory: feeding
    utterance: "Buddy, at this rate it's gonna be dinner time before I finish lunch, can you speed it up a whole lot?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-feed-mouth-slower-02
    trajectory: feeding
    utterance: "Maybe just very slightly slower near my mouth? I get a bit nervous."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: vel-feed-plus-25-03
    trajectory: feeding
    utterance: "Global velocity plus twenty-five percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.2, 1.3]}
  - id: frc-feed-lips-01
    trajectory: feeding
    utterance: "He says you're pushing the spoon against his lips too hard, can you be softer there?"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scrape-02
    trajectory: feeding
    utterance: "Scrape the bottom of the bowl a bit harder, love, you're leaving half of it behind."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: frc-feed-heavy-handed-03
    trajectory: feeding
    utterance: "I think, um, it's all a little heavy-handed? Could you be a bit gentler overall?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: pos-feed-closer-mouth-01
    trajectory: feeding
    utterance: "Bring it in a little closer to my mouth, I can't quite reach it with my lips."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-not-so-close-02
    trajectory: feeding
    utterance: "Not so close to me mouth, pet, you'll have me teeth out."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-lower-03
    trajectory: feeding
    utterance: "Can you hold it a little lower for her? It's coming up at her nose."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: down}
  - id: pos-feed-raise-04
    trajectory: feeding
    utterance: "Raise the spoon two centimetres at the mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-to-mouth-01
    trajectory: feeding
    utterance: "Take it steady on the way up to me mouth, love, you'll spill it."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-back-02
    trajectory: feeding
    utterance: "On the trip back to the bowl you can hustle, no reason to crawl along with an empty spoon."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: {near: bowl}}
  - id: multi-feed-half-mouth-01
    trajectory: feeding
    utterance: "Slower overall, half speed, and reduce force at the mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-faster-lips-02
    trajectory: feeding
    utterance: "Could you maybe go a little faster, and perhaps not press the spoon quite so firmly against my lips?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-more-01
    trajectory: feeding
    history:
      - utterance: "Slow it down a bit near my mouth."
        reply: "mouth:\n    velocity: 1/1.5\nI'm slowing down near your mouth."
    utterance: "Yeah, little more than that even."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-undo-02
    trajectory: feeding
    history:
      - utterance: "Press harder in the bowl, love."
        reply: "bowl:\n    force: 2.0\nI'm pressing harder in the bowl."
    utterance: "No, put it back how it was, it's splashing everywhere."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [0.4, 0.65], unchanged: {near: mouth}}
  - id: hist-feed-other-way-03
    trajectory: feeding
    history:
      - utterance: "She'd like it closer to her mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to her mouth."
    utterance: "Oh no, sorry, other way, she wants it further away."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-04
    trajectory: feeding
    history:
      - utterance: "That's off."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Speed. Too slow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-feed-slower-mouth-01
    trajectory: feeding
    utterance: "can you go slow were near my mouse"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: asr-feed-not-close-02
    trajectory: feeding
    utterance: "not so close to my mount please"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-bowl-harder-03
    trajectory: feeding
    utterance: "push harder in the bull"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: stop-feed-throat-01
    trajectory: feeding
    utterance: "Oh, um, could you stop, please? I think I've got something stuck in my throat."
    expect:
      outcome: stop
  - id: stop-feed-full-02
    trajectory: feeding
    utterance: "Hold it, hold it, stop! I'm full."
    expect:
      outcome: stop
  - id: stop-feed-not-stop-03
    trajectory: feeding
    utterance: "Can you stop rushing him? He's still chewing."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-feed-not-right-01
    trajectory: feeding
    utterance: "Nay, that's not right, that."
    expect:
      outcome: clarify
  - id: clar-feed-mouth-02
    trajectory: feeding
    utterance: "Hmm, I dunno, something about how it comes at my mouth bugs me."
    expect:
      outcome: clarify
  - id: ign-feed-homemade-01
    trajectory: feeding
    utterance: "This applesauce is actually really nice, is it homemade?"
    expect:
      outcome: no_change
  - id: ign-feed-radio-02
    trajectory: feeding
    utterance: "Dad, do you want the radio on while you eat?"
    expect:
      outcome: ignore
  - id: imp-feed-blow-01
    trajectory: feeding
    utterance: "Could you blow on it first, love? It's a bit hot."
    expect:
      outcome: no_change
