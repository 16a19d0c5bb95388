# cases/heldout42: held-back set, never tune on it (see README.md)
# Part A, built-in scenario "feeding" (bowl to mouth three times, slowly).
# Voices: an older Yorkshire woman, a terse lab engineer, a carer speaking for a client,
# a chatty American retiree, a hedging Englishman, a badly recognised speaker (asr-).
cases:
  # --- velocity -------------------------------------------------------------------------------
  - id: vel-feed-dead-before-01
    trajectory: feeding
    utterance: "Ee, I'll be dead before that spoon gets here. Speed it up, love."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-teeny-02
    trajectory: feeding
    utterance: "Could you bring it a teeny bit slower, hon? I get flustered."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-feed-twice-03
    trajectory: feeding
    utterance: "Set speed to twice current."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}

  # --- force ----------------------------------------------------------------------------------
  - id: frc-feed-lip-01
    trajectory: feeding
    utterance: "He's saying the spoon's pressing on his lip too hard."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scoop-02
    trajectory: feeding
    utterance: "I think, um, maybe you could scoop a bit more firmly in the bowl?"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.05, 1.6], unchanged: {near: mouth}}
  - id: frc-feed-third-03
    trajectory: feeding
    utterance: "Contact force down by one third."
    expect:
      outcome: change
      force: {at: all, factor: [0.63, 0.7]}

  # --- position -------------------------------------------------------------------------------
  - id: pos-feed-stretch-01
    trajectory: feeding
    utterance: "Bring it a bit nearer me mouth, love, I'm having to stretch."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-up-my-nose-02
    trajectory: feeding
    utterance: "Whoa, don't come so close to my face, you're practically up my nose!"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-lower-03
    trajectory: feeding
    utterance: "Could you perhaps hold the spoon a tiny bit lower when it gets to me? I'm having to look up at it."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: down}

  # --- stage ----------------------------------------------------------------------------------
  - id: stage-feed-see-it-coming-01
    trajectory: feeding
    utterance: "Could you slow down on the way to her mouth? She likes to see it coming."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-return-02
    trajectory: feeding
    utterance: "Return to bowl: increase speed."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: {near: bowl}}
  - id: stage-feed-nip-back-03
    trajectory: feeding
    utterance: "You can nip back to the bowl a lot quicker, love, it's only the bit coming to me I want slow."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: [1.8, 3.0], unchanged: {near: bowl}}

  # --- several changes ------------------------------------------------------------------------
  - id: multi-feed-mouth-both-01
    trajectory: feeding
    utterance: "Could you slow down near my mouth and maybe not push the spoon in so hard?"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-scopes-02
    trajectory: feeding
    utterance: "Speed up twenty percent, and halve force at the bowl."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
      force: {at: {near: bowl}, factor: [0.45, 0.62], unchanged: {near: mouth}}

  # --- history --------------------------------------------------------------------------------
  - id: hist-feed-still-quick-01
    trajectory: feeding
    history:
      - utterance: "Slow down near her mouth."
        reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near her mouth."
    utterance: "A little bit more, she's still finding it quick."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-answer-02
    trajectory: feeding
    history:
      - utterance: "Oh dear, I'm not sure about this."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "I suppose it's just all a bit fast, really."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-feed-too-close-now-03
    trajectory: feeding
    history:
      - utterance: "Come closer to me mouth, love."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Ooh no, that's too close now, back off a bit."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}

  # --- speech recognition damage --------------------------------------------------------------
  - id: asr-feed-mouse-01
    trajectory: feeding
    utterance: "your to close to my mouse back off"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-ball-02
    trajectory: feeding
    utterance: "slow down buy the ball"
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down}
  - id: asr-feed-sped-up-03
    trajectory: feeding
    utterance: "could you sped up a bit its taking for ever"
    expect:
      outcome: change
      velocity: {at: all, factor: up}

  # --- stop and not-a-stop --------------------------------------------------------------------
  - id: stop-feed-coughing-01
    trajectory: feeding
    utterance: "Please stop, she's started coughing."
    expect:
      outcome: stop
  - id: stop-feed-second-02
    trajectory: feeding
    utterance: "Sorry, could you, um, could you just stop for a second?"
    expect:
      outcome: stop
  - id: stop-feed-waving-03
    trajectory: feeding
    utterance: "Stop waving that spoon about so fast, love, you'll have it all down me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}

  # --- unclear --------------------------------------------------------------------------------
  - id: clar-feed-not-how-01
    trajectory: feeding
    utterance: "Hmm, no, that's not how I like it, honey."
    expect:
      outcome: clarify
  - id: clar-feed-looks-off-02
    trajectory: feeding
    utterance: "That approach trajectory looks off."
    expect:
      outcome: clarify

  # --- small talk -----------------------------------------------------------------------------
  - id: ign-feed-homemade-01
    trajectory: feeding
    utterance: "Ooh, this is grand, did somebody make it fresh?"
    expect:
      outcome: no_change
  - id: ign-feed-drink-02
    trajectory: feeding
    utterance: "Mum, do you want a drink of water after this?"
    expect:
      outcome: ignore

  # --- impossible -----------------------------------------------------------------------------
  - id: imp-feed-cool-01
    trajectory: feeding
    utterance: "Could you cool it down for me first? It looks hot."
    expect:
      outcome: no_change
  - id: imp-feed-fork-02
    trajectory: feeding
    utterance: "Would you mind feeding me with a fork instead?"
    expect:
      outcome: no_change
