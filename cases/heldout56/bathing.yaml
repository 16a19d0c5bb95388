# cases/heldout56: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "Ee, you're going at it like a bull at a gate, love. Steady on."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-pct-02
    trajectory: bathing
    note: "voice: ravi"
    utterance: "Give me twenty percent more speed on the whole run."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-bath-smidge-03
    trajectory: bathing
    note: "voice: tom"
    utterance: "I'm sorry, I don't want to be a bother, but could it maybe go just a smidge slower? Only a tiny bit."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: frc-bath-feather-01
    trajectory: bathing
    note: "voice: bev"
    utterance: "You know, I can barely feel that cloth, it's like being tickled with a feather, you can press on a lot more than that, I won't break."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-bath-wrist-02
    trajectory: bathing
    note: "voice: edna"
    utterance: "Mind, me wrist's a bit tender today, go canny on it there."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-halve-03
    trajectory: bathing
    note: "voice: ravi"
    utterance: "Cut the contact force in half, across the board."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-bath-up-01
    trajectory: bathing
    note: "voice: tom"
    utterance: "Would it be possible to, um, work a little further up my arm? If that's alright."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-bath-offwrist-02
    trajectory: bathing
    note: "voice: carol"
    utterance: "She doesn't want it going right onto the bone of her wrist, can you keep further away from there?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-elbow-03
    trajectory: bathing
    note: "voice: bev"
    utterance: "Honestly the bit that really needs doing is round my elbow, it gets ever so dry there, can you get in a bit closer to it?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-down-04
    trajectory: bathing
    note: "voice: edna"
    utterance: "Can you come down me arm a bit more, love, nearer the hand end."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}
  - id: stage-bath-leave-01
    trajectory: bathing
    note: "voice: ravi"
    utterance: "Faster on the return leg once you've finished wiping."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-start-02
    trajectory: bathing
    note: "voice: edna"
    utterance: "Don't come swooping in so quick at the beginning, love, it makes me jump."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-kitchen-01
    trajectory: bathing
    note: "voice: bev"
    utterance: "It's lovely, but could you slow it down and ease off the pressure a little? I'm not a kitchen floor."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-bath-scope-02
    trajectory: bathing
    note: "voice: ravi"
    utterance: "Speed up overall, but back off the force at the elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-again-01
    trajectory: bathing
    note: "voice: edna"
    history:
      - utterance: "Slow down a bit, would you?"
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Aye, and a bit more again."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-bath-putback-02
    trajectory: bathing
    note: "voice: tom"
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Oh, actually, no, sorry, could you put it back how it was before?"
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: hist-bath-meant-03
    trajectory: bathing
    note: "voice: carol"
    history:
      - utterance: "She says gentler on the wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
    utterance: "No, sorry, she meant her elbow, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: hist-bath-answer-04
    trajectory: bathing
    note: "voice: bev"
    history:
      - utterance: "Ooh, I don't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Well, it's just scrubbing away far too hard, that's all it is."
    expect:
      outcome: change
      force: {at: all, factor: [0.3, 0.6]}
  - id: asr-bath-jentell-01
    trajectory: bathing
    note: "voice: luis"
    utterance: "could you go a bit jen tler round the risk area"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-elbow-02
    trajectory: bathing
    note: "voice: luis"
    utterance: "go slow or near the el bow"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: asr-bath-forever-03
    trajectory: bathing
    note: "voice: luis"
    utterance: "fast or please its taking for ever"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: stop-bath-hurts-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "Stop! Stop, love, that's hurting me."
    expect:
      outcome: stop
  - id: stop-bath-toilet-02
    trajectory: bathing
    note: "voice: carol"
    utterance: "Can you stop, please? She needs the toilet."
    expect:
      outcome: stop
  - id: stop-bath-notstop-03
    trajectory: bathing
    note: "voice: tom"
    utterance: "Could you maybe stop pressing quite so hard on my arm?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: clar-bath-funny-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "Ooh, I'm not sure about that, it feels a bit funny, like."
    expect:
      outcome: clarify
  - id: clar-bath-wrist-02
    trajectory: bathing
    note: "voice: bev"
    utterance: "Hmm, something about it feels a bit odd round my wrist, I can't quite put my finger on it."
    expect:
      outcome: clarify
  - id: ign-bath-soap-01
    trajectory: bathing
    note: "voice: bev"
    utterance: "My daughter got me this lavender soap for my birthday, smells gorgeous, doesn't it?"
    expect:
      outcome: ignore
  - id: ign-bath-clipboard-02
    trajectory: bathing
    note: "voice: ravi"
    utterance: "Sam, can you pass me that clipboard?"
    expect:
      outcome: ignore
  - id: imp-bath-water-01
    trajectory: bathing
    note: "voice: edna"
    utterance: "Can you put a drop more hot in the water, love? It's gone stone cold."
    expect:
      outcome: no_change
