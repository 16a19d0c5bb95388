# cases/heldout41: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Ee, you're going at it like a train, pet. Slow yourself down."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-touch-faster-02
    trajectory: bathing
    note: "voice: Harold, hedges a lot"
    utterance: "I don't want to be a bother, but maybe you could perhaps speed up just a touch?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-bath-fifty-pct-03
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    utterance: "Fifty percent more speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.42, 1.58]}
  - id: frc-bath-harder-01
    trajectory: bathing
    note: "voice: Gary, chatty"
    utterance: "You know, I can hardly feel that cloth at all, I've had firmer handshakes from my grandson, give it a proper scrub would you"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-much-gentler-02
    trajectory: bathing
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Her skin's very thin, she bruises like a peach, so you'll need to be a lot gentler with her."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-bath-elbow-softer-03
    trajectory: bathing
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Not so hard on me elbow, it's been giving me gyp."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-wrist-slightly-04
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    utterance: "Slightly more pressure at the wrist."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.04, 1.6], unchanged: {near: left elbow}}
  - id: pos-bath-away-elbow-01
    trajectory: bathing
    note: "voice: Gary, chatty"
    utterance: "Keep well clear of my elbow, I had surgery on it last spring, just don't go near it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: pos-bath-toward-wrist-02
    trajectory: bathing
    note: "voice: Harold, hedges a lot"
    utterance: "I think, if it's alright, you might want to come in a little closer to my wrist? You're sort of missing it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: pos-bath-up-shoulder-03
    trajectory: bathing
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Could you go further up his arm, past the elbow, towards his shoulder? That bit never gets washed."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: stage-bath-leave-01
    trajectory: bathing
    note: "voice: Gary, chatty"
    utterance: "Once you're all done and heading off, feel free to zip away quicker, no need to dawdle on the way out."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: {near: left wrist}}
  - id: stage-bath-start-02
    trajectory: bathing
    note: "voice: Harold, hedges a lot"
    utterance: "Um, when you're first coming over to me, could you maybe come a bit slower? It makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.5, 0.95], unchanged: {near: left wrist}}
  - id: multi-bath-halve-double-01
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    utterance: "Halve the speed, double the force."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
      force: {at: all, factor: [1.9, 2.1]}
  - id: multi-bath-quick-elbow-02
    trajectory: bathing
    note: "voice: Marisol, carer speaking for the person"
    utterance: "She'd like it a bit quicker overall, but go gentle around her elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-more-01
    trajectory: bathing
    note: "voice: Edna, older woman, north-east English dialect"
    history:
      - utterance: "Press harder, love."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Go on, a bit more yet, pet."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: hist-bath-undo-02
    trajectory: bathing
    note: "voice: Gary, chatty"
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Actually, no, that's too quick for me, can you put it back how it was before?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.65]}
  - id: hist-bath-answer-03
    trajectory: bathing
    note: "voice: Harold, hedges a lot"
    history:
      - utterance: "Hmm, I'm not sure about that bit by my elbow."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
    utterance: "It's, um, I suppose it's rubbing a bit too hard there?"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-correct-04
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    history:
      - utterance: "Slower at the wrist."
        reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down at your wrist."
    utterance: "Correction: elbow, not wrist."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down}
  - id: asr-bath-faster-01
    trajectory: bathing
    note: "voice: Walter, badly recognised speech"
    utterance: "go a bit fast or if you like"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-bath-wrist-gentle-02
    trajectory: bathing
    note: "voice: Walter, badly recognised speech"
    utterance: "could you be gentle or around my rest"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-harder-03
    trajectory: bathing
    note: "voice: Edna, older woman, north-east English dialect (through speech recognition)"
    utterance: "you can press hard her than that love"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: stop-bath-01
    trajectory: bathing
    note: "voice: Gary, chatty"
    utterance: "Whoa, whoa, stop, stop, I need to sneeze."
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Stop please, she's gone pale, we need a minute."
    expect:
      outcome: stop
  - id: stop-bath-not-short-of-elbow-03
    trajectory: bathing
    note: "voice: Harold, hedges a lot; not a stop"
    utterance: "Could you perhaps stop a little short of my elbow each time?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: clar-bath-01
    trajectory: bathing
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Ooh, I'm not keen on that, pet."
    expect:
      outcome: clarify
  - id: clar-bath-wrist-02
    trajectory: bathing
    note: "voice: Raj, terse lab engineer"
    utterance: "Something's off at the wrist."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    note: "voice: Gary, chatty"
    utterance: "My wife used to do this for me before her hip went, bless her."
    expect:
      outcome: ignore
  - id: ign-bath-02
    trajectory: bathing
    note: "voice: Edna, older woman, north-east English dialect"
    utterance: "Our Maureen's coming round for her tea later."
    expect:
      outcome: ignore
  - id: imp-bath-feet-01
    trajectory: bathing
    note: "voice: Marisol, carer speaking for the person"
    utterance: "Can you do her feet as well while you're at it?"
    expect:
      outcome: no_change
