# cases/heldout54: held-back set, never tune on it (see README.md)
# part A: built-in scenario 'bathing'; voices are named in each note
cases:
  - id: vel-bath-bullgate-01
    trajectory: bathing
    note: "voice: Margaret"
    utterance: "Steady on, love, you're going at it like a bull at a gate."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-pct-02
    trajectory: bathing
    note: "voice: Dev"
    utterance: "Increase traverse speed fifty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.4, 1.6]}
  - id: vel-bath-hedge-03
    trajectory: bathing
    note: "voice: Priya"
    utterance: "Sorry, um, could it maybe go just a tiny bit quicker? If that's alright?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: frc-bath-welly-01
    trajectory: bathing
    note: "voice: Margaret"
    utterance: "Put a bit o' welly into it, I can hardly feel that cloth."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-pct-02
    trajectory: bathing
    note: "voice: Dev"
    utterance: "Contact force: take thirty percent off."
    expect:
      outcome: change
      force: {at: all, factor: [0.65, 0.75]}
  - id: frc-bath-fragile-03
    trajectory: bathing
    note: "voice: Rosa"
    utterance: "Mum's skin tears easily, so could you be a lot gentler with the cloth?"
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-bath-wrist-04
    trajectory: bathing
    note: "voice: Priya"
    utterance: "I think, maybe, it's slightly too firm around my wrist? Sorry."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: pos-bath-awaywrist-01
    trajectory: bathing
    note: "voice: Gary"
    utterance: "Could you stay a little further off my wrist? My watch strap rubbed it raw this morning."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-crook-02
    trajectory: bathing
    note: "voice: Rosa"
    utterance: "You're not quite reaching the crook of his elbow, can you get in closer there?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-pastelbow-03
    trajectory: bathing
    note: "voice: Margaret"
    utterance: "Go on up past me elbow, love, towards me shoulder."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-downwrist-04
    trajectory: bathing
    note: "voice: Priya"
    utterance: "Would you mind, um, working a bit further down, more towards my wrist?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}
  - id: stage-bath-approach-01
    trajectory: bathing
    note: "voice: Rosa"
    utterance: "He gets jumpy when it comes at him, so take the first bit, coming in, nice and slow."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [18, 19]}
  - id: stage-bath-leave-02
    trajectory: bathing
    note: "voice: Gary"
    utterance: "When you're all done and heading off, no need to hang around, you can scoot out of there faster."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [1, 2]}
  - id: multi-bath-arthritis-01
    trajectory: bathing
    note: "voice: Gary"
    utterance: "Go a little faster overall, but don't press so hard on my elbow, that's where the arthritis is."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-dev-02
    trajectory: bathing
    note: "voice: Dev"
    utterance: "One point five times the speed, half the contact force."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.4, 1.6]}
      force: {at: all, factor: [0.45, 0.55]}
  - id: hist-bath-more-01
    trajectory: bathing
    note: "voice: Margaret"
    history:
      - utterance: "Be a bit gentler."
        reply: "global:\n    force: 1/1.5\nI'll be a little gentler."
    utterance: "Aye, that's champion, bit more o' that."
    expect:
      outcome: change
      force: {at: all, factor: [0.5, 0.95]}
  - id: hist-bath-meantwrist-02
    trajectory: bathing
    note: "voice: Priya"
    history:
      - utterance: "Slow down near my elbow."
        reply: "left elbow:\n    velocity: 1/2.0\nI'm slowing down near your elbow."
    utterance: "Oh, sorry, no, I meant my wrist, not my elbow, sorry."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down}
  - id: hist-bath-clarify-03
    trajectory: bathing
    note: "voice: Rosa"
    history:
      - utterance: "Hmm, not like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "She says it's too heavy on her arm."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-bath-gentle-01
    trajectory: bathing
    note: "voice: Walt"
    utterance: "go a little jen tell her on my risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-harder-02
    trajectory: bathing
    note: "voice: Walt"
    utterance: "you can press hard are i can barely feel it"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-bath-slowdone-03
    trajectory: bathing
    note: "voice: Margaret"
    utterance: "slow done a bit love your going to fast"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: stop-bath-pinch-01
    trajectory: bathing
    note: "voice: Gary"
    utterance: "Stop, stop, stop, that's pinching!"
    expect:
      outcome: stop
  - id: stop-bath-thatlldo-02
    trajectory: bathing
    note: "voice: Margaret"
    utterance: "Right, that'll do, stop now, love."
    expect:
      outcome: stop
  - id: stop-bath-notstop-03
    trajectory: bathing
    note: "voice: Priya"
    utterance: "Could you stop rubbing quite so hard round my elbow?"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: clar-bath-unsure-01
    trajectory: bathing
    note: "voice: Priya"
    utterance: "Hmm. I'm not sure I like this."
    expect:
      outcome: clarify
  - id: clar-bath-wife-02
    trajectory: bathing
    note: "voice: Gary"
    utterance: "That's not how my wife used to do it, I'll tell you that."
    expect:
      outcome: clarify
  - id: ign-bath-game-01
    trajectory: bathing
    note: "voice: Gary"
    utterance: "Did you catch the ball game last night? What a finish."
    expect:
      outcome: ignore
  - id: ign-bath-susan-02
    trajectory: bathing
    note: "voice: Margaret"
    utterance: "Our Susan's fetching the little uns round after dinner."
    expect:
      outcome: ignore
  - id: imp-bath-cold-01
    trajectory: bathing
    note: "voice: Margaret"
    utterance: "That cloth's gone stone cold, warm it up for us, will you?"
    expect:
      outcome: no_change
