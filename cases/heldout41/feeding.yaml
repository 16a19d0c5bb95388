# cases/heldout41: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-faster-01
    trajectory: feeding
    note: "voice: Gary, chatty"
    utterance: "I'll be here till Christmas at this rate, could you speed things up a bit?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-shift-on-02
    trajectory: feeding
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Ee, you're slow as a week of wet Sundays, get a shift on, love."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-triple-03
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Three times the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.85, 3.0]}
  - id: vel-feed-little-slower-04
    trajectory: feeding
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Slow it down a little for her, she's still chewing."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: frc-feed-lips-01
    trajectory: feeding
    note: "voice: Harold, hedges a lot"
    utterance: "Could you maybe not push the spoon against my lips quite so firmly?"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Press harder into the bowl on the scoop. Getting half-empty spoons."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: frc-feed-lighten-03
    trajectory: feeding
    note: "voice: Gary, chatty"
    utterance: "Everything's a bit heavy-handed today, just lighten your touch all round would you."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: pos-feed-nearer-mouth-01
    trajectory: feeding
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "I can't reach that, pet, bring it nearer me mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-keep-back-02
    trajectory: feeding
    note: "voice: Marisol, carer speaking for the person"
    utterance: "She doesn't like it so close to her face, can you keep it back a bit?"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    trajectory: feeding
    note: "voice: Harold, hedges a lot"
    utterance: "Would you mind holding it a touch higher? I have to sort of crane down."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-to-mouth-01
    trajectory: feeding
    note: "voice: Gary, chatty"
    utterance: "On the way up to my mouth you can slow right down, I keep flinching when it comes at me."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-return-02
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Return trip to the bowl can be faster."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: {near: mouth}}
  - id: stage-feed-first-in-03
    trajectory: feeding
    note: "voice: Marisol, carer speaking for the person"
    utterance: "When you first come in at the start, take it slowly, she startles easily."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: {near: mouth}}
  - id: multi-feed-closer-faster-01
    trajectory: feeding
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Bring it a bit closer and don't be so slow about it."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-fast-light-02
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Faster overall, lighter contact at the mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-more-01
    trajectory: feeding
    note: "voice: Marisol, carer speaking for the person"
    history:
      - utterance: "Go a bit faster for her."
        reply: "global:\n    velocity: 1.5\nI'm going a little faster."
    utterance: "She says a little more."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: hist-feed-too-close-02
    trajectory: feeding
    note: "voice: Gary, chatty"
    history:
      - utterance: "Bring the spoon closer to my mouth, I'm straining."
        reply: "mouth:\n    attract: 2.0\nI'm bringing the spoon closer to your mouth."
    utterance: "Whoa, now it's practically up my nose, back it off a touch."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-03
    trajectory: feeding
    note: "voice: Harold, hedges a lot"
    history:
      - utterance: "Hmm, I don't know about this."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Well, I suppose it's all just a little bit quick for me?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-feed-mouse-01
    trajectory: feeding
    note: "voice: Walter, badly recognised speech"
    utterance: "your too close to my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-quicker-02
    trajectory: feeding
    note: "voice: Walter, badly recognised speech"
    utterance: "could you go quick her"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-feed-ball-03
    trajectory: feeding
    note: "voice: Walter, badly recognised speech"
    utterance: "press a bit harder in the ball when you scoop"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: stop-feed-01
    trajectory: feeding
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Stop, stop, I've got a bit caught in me throat."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    note: "voice: Harold, hedges a lot"
    utterance: "Sorry, could you please stop now? I think I'm quite full."
    expect:
      outcome: stop
  - id: stop-feed-not-rushing-03
    trajectory: feeding
    note: "voice: Gary, chatty; not a stop"
    utterance: "Stop rushing me, I'm not a racing pigeon, there's no hurry."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-feed-mouth-01
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Not right at the mouth."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Hmm, she's not happy with something, I can't tell what."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "This soup's lovely, is it leek and potato?"
    expect:
      outcome: no_change
  - id: ign-feed-02
    trajectory: feeding
    note: "voice: Gary, chatty"
    utterance: "My missus makes a cracking shepherd's pie, you'd love it, if you ate."
    expect:
      outcome: ignore
  - id: imp-feed-warm-01
    trajectory: feeding
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Could you warm it up a bit for her first, it's gone cold?"
    expect:
      outcome: no_change
