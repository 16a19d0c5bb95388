# cases/heldout34: held-back set, never tune on it (see README.md)
# Voices (invented): Mavis, 80s, West Yorkshire dialect; Raj, lab engineer, terse;
# Lena, home carer speaking for her client; Bernie, chatty retired American;
# Priya, hedges a lot; Tomasz, strong accent, badly recognised (utterances are ASR output).
cases:
  - id: vel-feed-up-01
    note: "voice: Lena"
    trajectory: feeding
    utterance: "Could you speed it up a bit? Her dinner's going cold at this rate."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-much-slower-02
    note: "voice: Mavis"
    trajectory: feeding
    utterance: "Eeh, there's no rush, love, take it a lot slower."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-feed-times-03
    note: "voice: Raj"
    trajectory: feeding
    utterance: "Velocity times one point five, whole cycle."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.45, 1.55]}
  - id: vel-feed-mouth-04
    note: "voice: Priya"
    trajectory: feeding
    utterance: "Could you maybe, um, go a little slower right at my mouth?"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: [0.55, 0.97], unchanged: {near: bowl}}
  - id: frc-feed-lips-01
    note: "voice: Bernie"
    trajectory: feeding
    utterance: "You're kinda jamming that spoon against my lips, go easier, okay?"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    note: "voice: Priya"
    trajectory: feeding
    utterance: "Um, you're maybe scraping the bowl a little too hard? It makes a noise."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: frc-feed-bowl-03
    note: "voice: Raj"
    trajectory: feeding
    utterance: "Bowl contact force up fifty percent."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.3, 1.6], unchanged: {near: mouth}}
  - id: pos-feed-nearer-01
    note: "voice: Mavis"
    trajectory: feeding
    utterance: "Bring it a bit nearer me mouth, love, I can't reach."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-away-02
    note: "voice: Lena"
    trajectory: feeding
    utterance: "You're a bit too close to his face, back off a touch."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    note: "voice: Bernie"
    trajectory: feeding
    utterance: "Could you hold it up a little higher when it gets to me? I'm sitting up straighter today."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-to-mouth-01
    note: "voice: Priya"
    trajectory: feeding
    utterance: "Maybe, um, go slower just on the way up to my mouth? The spoon wobbles a bit."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-return-02
    note: "voice: Raj"
    trajectory: feeding
    utterance: "Faster on the return legs to the bowl."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]}
  - id: multi-feed-slower-mouth-01
    note: "voice: Bernie"
    trajectory: feeding
    utterance: "Slow it down, and don't push the spoon so hard into my mouth, I'm not a baby!"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-faster-closer-02
    note: "voice: Raj"
    trajectory: feeding
    utterance: "Speed up thirty percent and come closer to the mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.35]}
      position: {at: {near: mouth}, toward: mouth}
  - id: hist-feed-halfway-01
    note: "voice: Lena"
    trajectory: feeding
    history:
      - utterance: "Could you go slower for her?"
        reply: "global:\n    velocity: 1/2.0\nI'm going half as fast."
    utterance: "That's a bit too slow now, meet her halfway."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.8]}
  - id: hist-feed-more-02
    note: "voice: Priya"
    trajectory: feeding
    history:
      - utterance: "I think the spoon's a bit far from my mouth."
        reply: "mouth:\n    attract: 1.5\nI'm bringing the spoon a little closer to your mouth."
    utterance: "Maybe just a little bit more, if that's alright?"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: hist-feed-bowl-not-mouth-03
    note: "voice: Tomasz"
    trajectory: feeding
    history:
      - utterance: "the spoon is too hard at the mouse"
        reply: "mouth:\n    force: 1/2.0\nI'm pressing more gently at your mouth."
    utterance: "no no i say the bowl not the mouse"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down}
  - id: hist-feed-less-04
    note: "voice: Bernie"
    trajectory: feeding
    history:
      - utterance: "Press harder in the bowl, would ya?"
        reply: "bowl:\n    force: 2.0\nI'm pressing harder in the bowl."
    utterance: "Ooh, a smidge less than that."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [0.55, 0.97], unchanged: {near: mouth}}
  - id: asr-feed-away-01
    note: "voice: Tomasz"
    trajectory: feeding
    utterance: "back away from my mouse a little"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-faster-02
    note: "voice: Tomasz"
    trajectory: feeding
    utterance: "fast a please i am hungry"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-feed-bowl-03
    note: "voice: Tomasz"
    trajectory: feeding
    utterance: "use less force in the bowel"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: stop-feed-01
    note: "voice: Bernie"
    trajectory: feeding
    utterance: "Oh! Stop, stop, I'm gonna sneeze!"
    expect:
      outcome: stop
  - id: stop-feed-02
    note: "voice: Priya"
    trajectory: feeding
    utterance: "Sorry, could you, um, stop for now? I think I'm full."
    expect:
      outcome: stop
  - id: stop-feed-not-03
    note: "voice: Lena"
    trajectory: feeding
    utterance: "Stop shoving it so close to his mouth, he doesn't like that."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: clar-feed-01
    note: "voice: Lena"
    trajectory: feeding
    utterance: "She's not happy with that, I don't think."
    expect:
      outcome: clarify
  - id: clar-feed-02
    note: "voice: Raj"
    trajectory: feeding
    utterance: "Mouth approach feels wrong."
    expect:
      outcome: clarify
  - id: ign-feed-01
    note: "voice: Bernie"
    trajectory: feeding
    utterance: "Mm, this applesauce is actually pretty darn good."
    expect:
      outcome: ignore
  - id: ign-feed-02
    note: "voice: Mavis"
    trajectory: feeding
    utterance: "Hang on, was that the doorbell? Probably the postman."
    expect:
      outcome: ignore
  - id: imp-feed-01
    note: "voice: Priya"
    trajectory: feeding
    utterance: "Could you maybe put a little sugar on it?"
    expect:
      outcome: no_change
