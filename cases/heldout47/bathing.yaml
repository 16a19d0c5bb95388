# cases/heldout47: held-back set, never tune on it (see README.md)
# Part A: built-in scenario 'bathing'. Voices are named in each case's note.
cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Eeh, you're going at it a bit sharpish, love, slow yourself down."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-pct-02
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    utterance: "Increase wiping speed twenty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-bath-wrist-03
    trajectory: bathing
    note: "voice: Priya, hedges a lot"
    utterance: "Um, sorry, could you maybe not rush quite so much when you're down by my wrist?"
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-gentler-01
    trajectory: bathing
    note: "voice: Maria, carer speaking for the person"
    utterance: "She's saying it's a bit rough on her skin, can you ease off the pressure a little?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-bath-harder-02
    trajectory: bathing
    note: "voice: Doug, chatty American retiree"
    utterance: "You know, I could honestly take a whole lot more pressure than that, I barely feel the thing, give it some real elbow grease."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-bath-elbow-03
    trajectory: bathing
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Don't press so hard on my elbow, love, it's nowt but bone there."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-wrist-04
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    utterance: "More force at the wrist. Elbow is fine."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: up, unchanged: {near: left elbow}}
  - id: pos-bath-up-01
    trajectory: bathing
    note: "voice: Doug, chatty American retiree"
    utterance: "Could you go on a bit further up my arm, past the elbow there?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-away-02
    trajectory: bathing
    note: "voice: Priya, hedges a lot"
    utterance: "I think, um, maybe you're getting a little too close to my wrist?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-down-03
    trajectory: bathing
    note: "voice: Maria, carer speaking for the person"
    utterance: "He'd like you to work lower down his arm, more toward the wrist end."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}
  - id: stage-bath-approach-01
    trajectory: bathing
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "When you first come over to me, come in a bit steadier, it gives me a fright swinging in like that."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 8, 12, 16]}
  - id: stage-bath-retreat-02
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    utterance: "Faster on the final retreat. Contact speed unchanged."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15]}
  - id: multi-bath-slowsoft-01
    trajectory: bathing
    note: "voice: Doug, chatty American retiree"
    utterance: "Okay buddy, two things: slow it down some, and lighten up on the pressure too, you're scrubbing me like a dirty pot."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-scope-02
    trajectory: bathing
    note: "voice: Priya, hedges a lot"
    utterance: "Could you maybe go a bit faster overall, but, um, be softer just around the elbow?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-more-01
    trajectory: bathing
    note: "voice: Edna, 82, Yorkshire dialect"
    history:
      - utterance: "Press a bit harder, love."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Ooh, that's better, love, just a smidgen more yet."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: hist-bath-undo-02
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    history:
      - utterance: "Double the speed."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Negative on that, back to the previous setting."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.6]}
  - id: hist-bath-meant-03
    trajectory: bathing
    note: "voice: Maria, carer speaking for the person"
    history:
      - utterance: "She says go gentler on the wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
    utterance: "Oh dear, my mistake, it's her elbow she was on about, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: hist-bath-answer-04
    trajectory: bathing
    note: "voice: Doug, chatty American retiree"
    history:
      - utterance: "Hmm, that's not quite doing it for me."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Well, I guess it's that you're kinda pushing down on me a little too hard."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: asr-bath-gentle-01
    trajectory: bathing
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "could you be more jen tell on the risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-quicker-02
    trajectory: bathing
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "you could go a bit quick or than this"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-bath-elbow-03
    trajectory: bathing
    note: "voice: Frank, speech badly recognised (ASR output)"
    utterance: "press hard are on the elbow please"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: stop-bath-01
    trajectory: bathing
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Stop, love, stop, I need to sneeze."
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    note: "voice: Doug, chatty American retiree"
    utterance: "Whoa, whoa, okay, stop for a second, my phone's ringing."
    expect:
      outcome: stop
  - id: stop-bath-not-03
    trajectory: bathing
    note: "voice: Maria, carer speaking for the person"
    utterance: "Can you stop scrubbing her so hard? She's wincing."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: clar-bath-01
    trajectory: bathing
    note: "voice: Priya, hedges a lot"
    utterance: "Hmm, I don't know, that just feels, um... odd?"
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "That's not right at all on my elbow."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    note: "voice: Doug, chatty American retiree"
    utterance: "My wife used to do this for me before her hip surgery, you know."
    expect:
      outcome: ignore
  - id: ign-bath-02
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    utterance: "Note to self: check the sponge wear after this run."
    expect:
      outcome: ignore
  - id: imp-bath-water-01
    trajectory: bathing
    note: "voice: Edna, 82, Yorkshire dialect"
    utterance: "Can you make the water a touch warmer, love? It's gone cold."
    expect:
      outcome: no_change
