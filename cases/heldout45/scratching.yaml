# cases/heldout45: held-back set, never tune on it (see README.md)

cases:
  - id: vel-scr-quicker-01
    trajectory: scratching
    utterance: "Can you scratch quicker? It's like a mosquito convention on there."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-scr-much-02
    trajectory: scratching
    utterance: "Eeh, you're ever so slow, love, get a shift on, much faster than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-scr-slight-03
    trajectory: scratching
    utterance: "Could you maybe, I don't know, ease off the speed just slightly?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: frc-scr-dig-01
    trajectory: scratching
    utterance: "You gotta dig in there a little more, buddy, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-scrape-02
    trajectory: scratching
    utterance: "Reduce force. It's scraping the skin."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-double-03
    trajectory: scratching
    utterance: "Mum says twice as hard, she likes a proper scratch."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}
  - id: frc-scr-much-04
    trajectory: scratching
    utterance: "Gosh, sorry, um, that's quite a lot harder than I'd like, could it be much, much lighter?"
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: pos-scr-up-01
    trajectory: scratching
    utterance: "It's itching further up, love, towards me elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-bony-02
    trajectory: scratching
    utterance: "Keep off the bony bit of his wrist, he doesn't like it there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-onto-03
    trajectory: scratching
    utterance: "Closer in to the wrist joint. You're a couple of centimetres off."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-approach-01
    trajectory: scratching
    utterance: "Um, on the way in, before you start, could you come in a little slower? It's a bit startling."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-retract-02
    trajectory: scratching
    utterance: "Retract faster after you finish."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]}
  - id: multi-scr-01
    trajectory: scratching
    utterance: "Okay so go a little faster and also dig in harder, it's really itchy today."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-02
    trajectory: scratching
    utterance: "Slow down a touch and don't scratch so hard, you'll have me skin off."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: hist-scr-more-01
    trajectory: scratching
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm speeding up."
    utterance: "Another step up on that."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-scr-undo-02
    trajectory: scratching
    history:
      - utterance: "Could you be gentler?"
        reply: "global:\n    force: 1/2.0\nI'm being gentler."
    utterance: "Oh, actually, sorry, could you put it back to how it was before? I think I preferred that."
    expect:
      outcome: change
      force: {at: all, factor: [1.6, 2.5]}
  - id: hist-scr-otherway-03
    trajectory: scratching
    history:
      - utterance: "Move it closer to her wrist."
        reply: "left wrist:\n    attract: 2.0\nI'm moving closer to her wrist."
    utterance: "No, the other way, she says."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: hist-scr-clarans-04
    trajectory: scratching
    history:
      - utterance: "Eh, that's kinda weird on my arm."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your arm?"
    utterance: "Lighter, I guess, that's all."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-scr-01
    trajectory: scratching
    utterance: "could you scratch a bit hard or it still itches"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-02
    trajectory: scratching
    utterance: "slow were for me please your going to quick"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-scr-03
    trajectory: scratching
    utterance: "its itching more up to words the elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-01
    trajectory: scratching
    utterance: "Oh, um, could you please stop? Sorry."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    utterance: "Hey, hey, stop, that's enough, I'm good."
    expect:
      outcome: stop
  - id: stop-scr-notstop-03
    trajectory: scratching
    utterance: "Stop scratching that hard, love, you'll draw blood."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: clar-scr-01
    trajectory: scratching
    utterance: "Nope. Not like that at all."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    utterance: "Eeh, it's all wrong, that, on me arm."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    utterance: "Dad, do you want a cup of tea after this?"
    expect:
      outcome: ignore
  - id: ign-scr-02
    trajectory: scratching
    utterance: "i think it going to rain today"
    expect:
      outcome: ignore
  - id: imp-scr-01
    trajectory: scratching
    utterance: "Could you get the spot in the middle of my back after? Can never reach it."
    expect:
      outcome: no_change
