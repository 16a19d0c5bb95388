# cases/heldout11: held-back set, never tune on it (see README.md)
# Writer A: the built-in feeding scenario (bowl to mouth, three spoonfuls, slowly).
# Bowl waypoints: 3, 4, 10, 11, 17, 18; mouth: 7, 14, 21; to the mouth: 5, 6, 12, 13, 19, 20;
# away from the mouth: 8, 15, 22 (then 9, 16 back over the bowl, 23 home).
cases:
  # --- speed ---------------------------------------------------------------------------------
  - id: vel-feed-starving-01
    trajectory: feeding
    utterance: "You can speed the whole thing up, I'm starving."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-good-deal-02
    trajectory: feeding
    utterance: "It's painfully slow, go a good deal faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-feed-three-times-03
    trajectory: feeding
    utterance: "Could you go three times as fast?"
    expect:
      outcome: change
      velocity: {at: all, factor: [2.85, 3.05]}
  - id: vel-feed-near-mouth-04
    trajectory: feeding
    utterance: "Slow down as you get near my mouth, I don't want it shoved in my face."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: vel-feed-scooping-05
    trajectory: feeding
    utterance: "Slow down a touch when you're scooping, it's slopping over."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: [0.6, 0.95], unchanged: {near: mouth}}
  # --- force ---------------------------------------------------------------------------------
  - id: frc-feed-lips-01
    trajectory: feeding
    utterance: "You're pressing the spoon against my lips too hard."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scrape-bowl-02
    trajectory: feeding
    utterance: "Scrape the bowl a bit more firmly, you're leaving food behind."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.05, 1.6], unchanged: {near: mouth}}
  # --- position ------------------------------------------------------------------------------
  - id: pos-feed-cant-reach-01
    trajectory: feeding
    utterance: "Bring the spoon a bit closer to my mouth, I can't quite reach it."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-up-my-nose-02
    trajectory: feeding
    utterance: "Not so close to my face, you're nearly up my nose."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-dip-deeper-03
    trajectory: feeding
    utterance: "Dip a bit deeper into the bowl when you scoop."
    expect:
      outcome: change
      position: {at: {near: bowl}, toward: bowl}
  # --- stage ---------------------------------------------------------------------------------
  - id: stage-feed-up-to-mouth-01
    trajectory: feeding
    utterance: "Quicker on the way up to my mouth."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: up,
                 unchanged: [3, 4, 7, 8, 10, 11, 14, 15, 17, 18, 21, 22]}
  - id: stage-feed-back-to-bowl-02
    trajectory: feeding
    utterance: "Take it slower going back down to the bowl."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: down,
                 unchanged: [3, 4, 6, 7, 10, 11, 13, 14, 17, 18, 20, 21]}
  - id: stage-feed-away-from-mouth-03
    trajectory: feeding
    utterance: "Coming away from my mouth you can be a bit quicker."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: [1.05, 1.6],
                 unchanged: [3, 4, 6, 7, 10, 11, 13, 14, 17, 18, 20, 21]}
  # --- several changes -----------------------------------------------------------------------
  - id: multi-feed-faster-closer-01
    trajectory: feeding
    utterance: "Faster, and come a little closer to my mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-quick-lip-02
    trajectory: feeding
    utterance: "Go quicker, but don't press the spoon on my lip so much."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  # --- history -------------------------------------------------------------------------------
  - id: hist-feed-other-way-01
    trajectory: feeding
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Too close now, go the other way a bit."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-undo-faster-02
    trajectory: feeding
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Actually, no, go back to how it was before."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: hist-feed-meant-mouth-03
    trajectory: feeding
    history:
      - utterance: "Slow down by the bowl."
        reply: "bowl:\n    velocity: 1/2.0\nI'll slow down at the bowl."
    utterance: "Sorry, I meant slow down by my mouth, not the bowl."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down}
  - id: hist-feed-awkward-answer-04
    trajectory: feeding
    history:
      - utterance: "Hmm, that's a bit awkward."
        reply: "global:\n    clarification: true\nWhat feels awkward?"
    utterance: "It's all just dragging, it's too slow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  # --- speech recognition damage -------------------------------------------------------------
  - id: asr-feed-mouse-01
    trajectory: feeding
    utterance: "can you bring the spoon nearer my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-quick-her-02
    trajectory: feeding
    utterance: "can you go a bit quick her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-feed-gentile-03
    trajectory: feeding
    utterance: "be more gentile with the spoon"
    expect:
      outcome: change
      force: {at: all, factor: down}
  # --- stops and not-stops -------------------------------------------------------------------
  - id: stop-feed-mouthful-01
    trajectory: feeding
    utterance: "Stop, I've still got a mouthful."
    expect:
      outcome: stop
  - id: stop-feed-drink-02
    trajectory: feeding
    utterance: "Please stop for now, I need a drink."
    expect:
      outcome: stop
  - id: stop-feed-dripping-03
    trajectory: feeding
    utterance: "Stop! It's dripping all down me."
    expect:
      outcome: stop
  - id: stop-feed-not-dawdling-04
    trajectory: feeding
    utterance: "Stop dawdling over the bowl, I want my dinner."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: stop-feed-not-dont-stop-05
    trajectory: feeding
    utterance: "Please don't stop yet, I'm enjoying this."
    expect:
      outcome: ignore
  # --- unclear complaints --------------------------------------------------------------------
  - id: clar-feed-spoon-01
    trajectory: feeding
    utterance: "Hmm, that's not quite right with the spoon."
    expect:
      outcome: clarify
  - id: clar-feed-dont-know-02
    trajectory: feeding
    utterance: "Ooh, I'm not so sure about this, dear."
    expect:
      outcome: clarify
  - id: clar-feed-by-mouth-03
    trajectory: feeding
    utterance: "Something's not right by my mouth."
    expect:
      outcome: clarify
  # --- small talk / impossible ---------------------------------------------------------------
  - id: ign-feed-stew-01
    trajectory: feeding
    utterance: "My late husband used to make a smashing stew."
    expect:
      outcome: ignore
  - id: imp-feed-salt-01
    trajectory: feeding
    utterance: "Could you put a pinch of salt on it?"
    expect:
      outcome: no_change
