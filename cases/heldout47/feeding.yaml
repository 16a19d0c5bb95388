# cases/heldout47: held-back set, never tune on it (see README.md)
# Part A: built-in scenario 'feeding'. Voices are named in each case's note.
cases:
  - id: vel-feed-pace-01
    trajectory: feeding
    note: "voice: Doug, chatty American retiree"
    utterance: "Honestly, at this rate I'll starve, can you pick up the pace?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-double-02
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Run it at double speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-feed-tiny-03
    trajectory: feeding
    note: "voice: Priya, hedges a lot"
    utterance: "Maybe just a tiny bit faster? If that's okay?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-feed-mouth-04
    trajectory: feeding
    note: "voice: Maria, carer speaking for the person"
    utterance: "Could you slow right down as the spoon gets near his mouth? He needs time to take it."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-mouth-01
    trajectory: feeding
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "You're pushing that spoon against me mouth a bit hard, love."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scoop-02
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Less force when scooping from the bowl."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: frc-feed-firmer-03
    trajectory: feeding
    note: "voice: Doug, chatty American retiree"
    utterance: "You can push a bit firmer overall, the spoon keeps slipping off the food."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: pos-feed-closer-01
    trajectory: feeding
    note: "voice: Priya, hedges a lot"
    utterance: "Could you, um, bring it a little closer to my mouth? I have to lean forward a bit."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-away-02
    trajectory: feeding
    note: "voice: Maria, carer speaking for the person"
    utterance: "Not so close to her face, she doesn't like it right up under her nose."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    trajectory: feeding
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Bring it up a bit higher, love, I can't bend me neck down that far."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-tomouth-01
    trajectory: feeding
    note: "voice: Doug, chatty American retiree"
    utterance: "On the trip up to my mouth, slow it down some, I keep thinking it's gonna spill."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-return-02
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Return leg after each bite can be faster."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: up, unchanged: {near: bowl}}
  - id: multi-feed-speedsoft-01
    trajectory: feeding
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Speed up a touch, love, and go gentler with the spoon at me mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-slowaway-02
    trajectory: feeding
    note: "voice: Priya, hedges a lot"
    utterance: "Um, could you go slower, and maybe not come quite so close to my mouth?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-more-01
    trajectory: feeding
    note: "voice: Doug, chatty American retiree"
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Yeah, and a little more on top of that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: hist-feed-other-02
    trajectory: feeding
    note: "voice: Maria, carer speaking for the person"
    history:
      - utterance: "He'd like it slower."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Oh, sorry, he meant the other way, quicker."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-feed-undo-03
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    history:
      - utterance: "Increase speed near the mouth."
        reply: "mouth:\n    velocity: 2.0\nI'm going faster near your mouth."
    utterance: "Scratch that, put it back."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-answer-04
    trajectory: feeding
    note: "voice: Edna, 82, Yorkshire dialect"
    history:
      - utterance: "Ooh, I don't like that, love."
        reply: "global:\n    clarification: true\nWhat don't you like about it?"
    utterance: "It's coming at me far too quick."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down}
  - id: asr-feed-mouth-01
    trajectory: feeding
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "can you slow down when your near my mouse please"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: asr-feed-faster-02
    trajectory: feeding
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "go a bit fast her with the spoon"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-feed-bowl-03
    trajectory: feeding
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "not so hard in the bowel please"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: stop-feed-01
    trajectory: feeding
    note: "voice: Doug, chatty American retiree"
    utterance: "Stop! Stop, I've got something caught in my throat."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    note: "voice: Raj, terse lab engineer"
    utterance: "Stop the arm, please, I need to reposition the tray."
    expect:
      outcome: stop
  - id: stop-feed-not-03
    trajectory: feeding
    note: "voice: Maria, carer speaking for the person"
    utterance: "Would you stop hurrying him along, he's not finished chewing yet."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down}
  - id: clar-feed-01
    trajectory: feeding
    note: "voice: Priya, hedges a lot"
    utterance: "Hmm, that's, um... I don't know, not quite?"
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Nay, that's not how I like it at me mouth."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    note: "voice: Doug, chatty American retiree"
    utterance: "Mmm, now that's a darn good soup."
    expect:
      outcome: ignore
  - id: ign-feed-02
    trajectory: feeding
    note: "voice: Maria, carer speaking for the person"
    utterance: "Do you want your cup of tea after this, Dad?"
    expect:
      outcome: ignore
  - id: imp-feed-cut-01
    trajectory: feeding
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Can you cut the meat up smaller for me, love?"
    expect:
      outcome: no_change
