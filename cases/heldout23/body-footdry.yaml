# cases/heldout23: held-back set, never tune on it (see README.md)
# Scene: both feet patted dry with a towel after a shower, toes up to the ankle, left then right.
# The scene has no frame (only up / down are defined), so no sideways shifts.
cases:
  # --- velocity -------------------------------------------------------------------------------
  - id: vel-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "You're going a bit fast for me, dear."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Could you go about fifty percent faster? The kettle's on."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.44, 1.56]}
  - id: vel-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Take your time on my left ankle, it's swollen today."
    expect:
      outcome: change
      velocity: {at: {near: left ankle}, factor: down, unchanged: {near: right ankle}}
  - id: vel-fdry-04
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Whip over the toes on my right foot a bit quicker, they're ticklish."
    expect:
      outcome: change
      velocity: {at: {near: right toes}, factor: up, unchanged: {near: left toes}}
  # --- force ----------------------------------------------------------------------------------
  - id: frc-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Pat a little bit harder, they're still damp."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "You'll rub my feet raw at this rate, ease off."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Go softer on my right ankle, I've got a blister coming there."
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: down, unchanged: {near: left ankle}}
  - id: frc-fdry-04
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Use about half the pressure on my feet, they're very thin-skinned."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  # --- position -------------------------------------------------------------------------------
  - id: pos-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Get right in between my toes on the left, that's where it stays wet."
    expect:
      outcome: change
      position: {at: {near: left toes}, toward: left toes}
  - id: pos-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Keep the towel off my right ankle, it's tender."
    expect:
      outcome: change
      position: {at: {near: right ankle}, away_from: right ankle}
  - id: pos-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "On my right foot, work a bit further up from the toes."
    expect:
      outcome: change
      position: {at: {near: right toes}, toward: right ankle}
  - id: pos-fdry-04
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Come in closer round my left ankle bone, you're missing it."
    expect:
      outcome: change
      position: {at: {near: left ankle}, toward: left ankle}
  # --- stage ----------------------------------------------------------------------------------
  - id: stage-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Coming down to my feet you could go a bit slower."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: {near: left toes}}
  - id: stage-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "When you're all done you can whisk the towel away faster."
    expect:
      outcome: change
      velocity: {at: [15, 16], factor: up, unchanged: {near: right toes}}
  - id: stage-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "On the way back out, go twice as fast, no need to hang about."
    expect:
      outcome: change
      velocity: {at: [15, 16], factor: [1.9, 2.1], unchanged: {near: right ankle}}
  # --- several changes ------------------------------------------------------------------------
  - id: multi-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Slower and gentler, please, my skin's like paper these days."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Quicker overall, but be softer on my left ankle."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left ankle}, factor: down, unchanged: {near: right ankle}}
  - id: multi-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "A little firmer on my left toes, and a bit quicker on the right foot."
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: up, unchanged: {near: right toes}}
      velocity: {at: {near: right toes}, factor: up, unchanged: {near: left toes}}
  - id: multi-fdry-04
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Pat harder on my right toes and get in closer to them."
    expect:
      outcome: change
      force: {at: {near: right toes}, factor: up, unchanged: {near: left toes}}
      position: {at: {near: right toes}, toward: right toes}
  # --- history --------------------------------------------------------------------------------
  - id: hist-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    history:
      - utterance: "Go slower."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Hmm, now that's a bit too slow, speed up a little."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: hist-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    history:
      - utterance: "Press harder on my left toes."
        reply: "left toes:\n    force: 2.0\nI'm pressing harder on your left toes."
    utterance: "Ah, forget that one, it felt nicer how it was."
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down, unchanged: {near: right toes}}
  - id: hist-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    history:
      - utterance: "Slow down on my right ankle."
        reply: "right ankle:\n    velocity: 1/2.0\nI'm slowing down at your right ankle."
    utterance: "And the same for the left one, please."
    expect:
      outcome: change
      velocity: {at: {near: left ankle}, factor: down, unchanged: {near: right ankle}}
  - id: hist-fdry-04
    trajectory: scenes/b-foot-drying.yaml
    history:
      - utterance: "That doesn't feel right on my left foot."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your left foot?"
    utterance: "You're dabbing at it too hard."
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down, unchanged: {near: right toes}}
  - id: hist-fdry-05
    trajectory: scenes/b-foot-drying.yaml
    history:
      - utterance: "A little faster."
        reply: "global:\n    velocity: 1.3\nI'm going a little faster."
    utterance: "A fair bit more than that, I've got my programme on at six."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-fdry-06
    trajectory: scenes/b-foot-drying.yaml
    history:
      - utterance: "Keep away from my right ankle."
        reply: "right ankle:\n    attract: 1/2.0\nI'm keeping away from your right ankle."
    utterance: "Oops, no, I meant the left ankle."
    expect:
      outcome: change
      position: {at: {near: left ankle}, away_from: left ankle}
  # --- speech-recognition damage --------------------------------------------------------------
  - id: asr-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "be more jen tell with my toes"
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down}
  - id: asr-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "slow down on my left uncle"
    expect:
      outcome: change
      velocity: {at: {near: left ankle}, factor: down, unchanged: {near: right ankle}}
  - id: asr-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "you can rub harder in between my tows"
    expect:
      outcome: change
      force: {at: {near: right toes}, factor: up}
  - id: asr-fdry-04
    trajectory: scenes/b-foot-drying.yaml
    utterance: "go a bit fast her please love"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-fdry-05
    trajectory: scenes/b-foot-drying.yaml
    utterance: "keep away from the right angle"
    expect:
      outcome: change
      position: {at: {near: right ankle}, away_from: right ankle}
  # --- stops and things that are not stops ----------------------------------------------------
  - id: stop-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Stop, that's plenty now."
    expect:
      outcome: stop
  - id: stop-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Stop it, you're hurting me!"
    expect:
      outcome: stop
  - id: stop-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Oh please stop, I need the loo."
    expect:
      outcome: stop
  - id: stop-fdry-04
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Don't stop now, you're nearly done."
    expect:
      outcome: ignore
  - id: stop-fdry-05
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Could you stop scrubbing so hard at my toes?"
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down}
  # --- unclear --------------------------------------------------------------------------------
  - id: clar-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Oh no, not like that, dear."
    expect:
      outcome: clarify
  - id: clar-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "My right foot feels a bit odd."
    expect:
      outcome: clarify
  - id: clar-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "I don't think I like that very much."
    expect:
      outcome: clarify
  # --- small talk -----------------------------------------------------------------------------
  - id: ign-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "These bathroom tiles are always so cold first thing."
    expect:
      outcome: ignore
  - id: ign-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Did you catch the football last night?"
    expect:
      outcome: ignore
  - id: ign-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "I used to dance every Saturday on these feet, you know."
    expect:
      outcome: ignore
  # --- impossible -----------------------------------------------------------------------------
  - id: imp-fdry-01
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Could you warm the towel up a bit first?"
    expect:
      outcome: no_change
  - id: imp-fdry-02
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Do my knees too while you're down there."
    expect:
      outcome: no_change
  - id: imp-fdry-03
    trajectory: scenes/b-foot-drying.yaml
    utterance: "Pop a bit of talc on them afterwards, would you?"
    expect:
      outcome: no_change
