# cases/heldout33: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: scratching. Contact waypoints 3-12 (all nearest the left wrist).
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-scr-little-quicker-01
    trajectory: scratching
    utterance: "Mum says it's a bit slow, can you go a little quicker for her?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-scr-twice-02
    trajectory: scratching
    utterance: "Run it at twice the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-scr-hurry-03
    trajectory: scratching
    utterance: "Och, yer far too slow at this, hurry it up a good bit."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  # ---------------------------------------------------------------- force
  - id: frc-scr-dig-in-01
    trajectory: scratching
    utterance: "Oh, that itch is really deep, you can dig in harder, I promise it won't hurt."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-slightly-firm-02
    trajectory: scratching
    utterance: "I think, perhaps, it might be just slightly too firm? Maybe?"
    expect:
      outcome: change
      force: {at: all, factor: [0.55, 0.95]}
  - id: frc-scr-one-point-five-03
    trajectory: scratching
    utterance: "Increase contact force by 1.5x."
    expect:
      outcome: change
      force: {at: all, factor: [1.45, 1.55]}
  - id: frc-scr-sandpaper-04
    trajectory: scratching
    utterance: "He's saying it feels like sandpaper, could you ease off quite a lot?"
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.6]}
  # ---------------------------------------------------------------- position
  - id: pos-scr-nearer-elbow-01
    trajectory: scratching
    utterance: "Naw, it's further up ma arm, nearer the elbow, that's where it's itchin'."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-up-arm-02
    trajectory: scratching
    utterance: "Could you, um, maybe scratch a little further up my arm?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-off-wrist-bone-03
    trajectory: scratching
    utterance: "Ooh, not right on the wrist bone, sweetheart, back off from there a little."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  # ---------------------------------------------------------------- stage
  - id: stage-scr-approach-slow-01
    trajectory: scratching
    utterance: "Approach phase: slow it down."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-pulling-away-02
    trajectory: scratching
    utterance: "Once you're done and pulling away from her arm, you can go quicker."
    expect:
      outcome: change
      velocity: {at: [13], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  # ---------------------------------------------------------------- multi
  - id: multi-scr-touch-faster-harder-01
    trajectory: scratching
    utterance: "Oh that's heavenly, but honey, could you go a touch faster and a teeny bit harder?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-scr-slow-elbow-02
    trajectory: scratching
    utterance: "Slow doon a wee bit, and shift up tae ma elbow, that's where the itch is."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
      position: {at: {near: left wrist}, toward: left elbow}
  # ---------------------------------------------------------------- history
  - id: hist-scr-increase-again-01
    trajectory: scratching
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Increase again."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-scr-in-between-02
    trajectory: scratching
    history:
      - utterance: "Could you be gentler, please?"
        reply: "global:\n    force: 1/2.0\nI'm pressing more gently."
    utterance: "Oh, hm, that's maybe a bit too light now. Somewhere in between?"
    expect:
      outcome: change
      force: {at: all, factor: [1.1, 1.9]}
  - id: hist-scr-answer-rough-03
    trajectory: scratching
    history:
      - utterance: "She says it's not quite right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "She means it's too rough on her skin."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-scr-back-to-wrist-04
    trajectory: scratching
    history:
      - utterance: "Scratch closer to my elbow, would you?"
        reply: "left elbow:\n    attract: 2.0\nI'm moving closer to your elbow."
    utterance: "Oh no, the other direction, hon, back down toward my wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-scr-faster-01
    trajectory: scratching
    utterance: "scratch fast or please"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-scr-harder-wrist-02
    trajectory: scratching
    utterance: "little hard are on the risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.05, 1.8]}
  - id: asr-scr-toward-elbow-03
    trajectory: scratching
    utterance: "move more to word the elbow please"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  # ---------------------------------------------------------------- stop
  - id: stop-scr-plenty-01
    trajectory: scratching
    utterance: "Okay, okay, stop please, that's plenty for now!"
    expect:
      outcome: stop
  - id: stop-scr-terse-02
    trajectory: scratching
    utterance: "Stop motion now."
    expect:
      outcome: stop
  - id: stop-scr-not-stop-timid-03
    trajectory: scratching
    utterance: "Ye can stop bein' so timid wi' it, scratch harder!"
    expect:
      outcome: change
      force: {at: all, factor: up}
  # ---------------------------------------------------------------- clarify
  - id: clar-scr-not-doing-it-01
    trajectory: scratching
    utterance: "Hmm, no, that's not really doing it for me."
    expect:
      outcome: clarify
  - id: clar-scr-odd-wrist-02
    trajectory: scratching
    utterance: "Er... I don't know, it's... it feels a bit odd around my wrist?"
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- ignore
  - id: ign-scr-telly-01
    trajectory: scratching
    utterance: "Mum, do you fancy the telly on once this is done?"
    expect:
      outcome: ignore
  - id: ign-scr-battery-02
    trajectory: scratching
    utterance: "Battery's at sixty percent, fine for now."
    expect:
      outcome: ignore
  # ---------------------------------------------------------------- impossible
  - id: imp-scr-knee-01
    trajectory: scratching
    utterance: "Och, now ma left knee's itchy, can ye do that instead?"
    expect:
      outcome: no_change
