# cases/heldout30: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-faster-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "Eh, you're going ever so slow, love, get a shift on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-bath-third-02
    trajectory: bathing
    note: "voice: raj"
    utterance: "Cut the speed by a third."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.62, 0.72]}
  - id: vel-bath-elbow-03
    trajectory: bathing
    note: "voice: bob"
    utterance: "You know, you could take your time a little more when you get up around my elbow, there's no rush there."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-fifty-01
    trajectory: bathing
    note: "voice: raj"
    utterance: "Increase contact force fifty percent."
    expect:
      outcome: change
      force: {at: all, factor: [1.45, 1.55]}
  - id: frc-bath-welly-02
    trajectory: bathing
    note: "voice: edna"
    utterance: "Give it a bit more welly, love, I'm not made of glass."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-wrist-03
    trajectory: bathing
    note: "voice: priya"
    utterance: "Um, maybe a tiny bit softer on the wrist, if that's okay?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.55, 0.95], unchanged: {near: left elbow}}
  - id: pos-bath-shoulder-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "If you could carry on a bit further up, toward me shoulder, that'd be grand."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-offelbow-02
    trajectory: bathing
    note: "voice: maria"
    utterance: "Keep a bit further off his elbow, please."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: pos-bath-wrist-03
    trajectory: bathing
    note: "voice: bob"
    utterance: "Could you get in closer around my wrist there? You're kinda missing a spot."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-bath-approach-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "Take it steadier coming in at the start, would you, you gave me a fright."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-leave-02
    trajectory: bathing
    note: "voice: priya"
    utterance: "Um, when you're finished and moving off, maybe you could go a bit quicker? Just that bit, I mean."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: [1.05, 1.6], unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-slowgentle-01
    trajectory: bathing
    note: "voice: maria"
    utterance: "She'd like it slower and a little gentler, please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-bath-fastlight-02
    trajectory: bathing
    note: "voice: bob"
    utterance: "Okay so speed it up overall, but press lighter on the elbow, alright?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-numbers-03
    trajectory: bathing
    note: "voice: raj"
    utterance: "Double speed. Half the pressure."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 2.2]}
      force: {at: all, factor: [0.45, 0.55]}
  - id: hist-bath-more-01
    trajectory: bathing
    note: "voice: edna"
    history:
      - utterance: "Could you go a little faster?"
        reply: "global:\n    velocity: 1.3\nI'm going a little faster."
    utterance: "Go on, a smidge more than that, love."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: hist-bath-undo-02
    trajectory: bathing
    note: "voice: priya"
    history:
      - utterance: "Be gentler on my wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "Oh, actually, sorry, could you put that back how it was?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.5, 2.2], unchanged: {near: left elbow}}
  - id: hist-bath-answer-03
    trajectory: bathing
    note: "voice: bob"
    history:
      - utterance: "Ugh, that's not nice."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's just dragging along so slowly, it's getting kinda tedious."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-bath-meant-04
    trajectory: bathing
    note: "voice: maria"
    history:
      - utterance: "Slow down near her wrist."
        reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down near her wrist."
    utterance: "Sorry, I meant her elbow, not her wrist."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down}
  - id: asr-bath-gentle-01
    trajectory: bathing
    note: "voice: gerald"
    utterance: "be a bit more jen till round the risk please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-slower-02
    trajectory: bathing
    note: "voice: gerald"
    utterance: "go a bit slow were please"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-bath-harder-03
    trajectory: bathing
    note: "voice: gerald"
    utterance: "press hard her on the elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: stop-bath-enough-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "Stop! Stop, love, that's enough."
    expect:
      outcome: stop
  - id: stop-bath-terse-02
    trajectory: bathing
    note: "voice: raj"
    utterance: "Stop the arm. Stop."
    expect:
      outcome: stop
  - id: stop-bath-notstop-03
    trajectory: bathing
    note: "voice: bob"
    utterance: "Could you stop scrubbing so hard? It's kinda raw."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: clar-bath-notright-01
    trajectory: bathing
    note: "voice: priya"
    utterance: "Hmm, I don't know, that doesn't feel quite right."
    expect:
      outcome: clarify
  - id: clar-bath-elbow-02
    trajectory: bathing
    note: "voice: edna"
    utterance: "Summat's not right round me elbow."
    expect:
      outcome: clarify
  - id: ign-bath-grandson-01
    trajectory: bathing
    note: "voice: bob"
    utterance: "My grandson's visiting this weekend, he's a real handful."
    expect:
      outcome: ignore
  - id: ign-bath-telly-02
    trajectory: bathing
    note: "voice: maria"
    utterance: "Mum, shall I put your programme on once we're done here?"
    expect:
      outcome: ignore
  - id: imp-bath-flannel-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "Can you warm that flannel up a bit? It's gone cold."
    expect:
      outcome: no_change
