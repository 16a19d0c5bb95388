# cases/heldout20: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-slow-01
    trajectory: bathing
    utterance: "There's no rush, dear, take it nice and slow."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-bitfaster-02
    trajectory: bathing
    utterance: "Honestly you could pick up the pace a little, I'll be here all day at this rate."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-bath-third-03
    trajectory: bathing
    utterance: "Go about a third faster than you are now."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.27, 1.4]}
  - id: frc-bath-elbowgrease-01
    trajectory: bathing
    utterance: "Put a bit more elbow grease into it, love."
    note: idiom, means effort overall, not the elbow
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: frc-bath-barely-02
    trajectory: bathing
    utterance: "The washcloth's barely touching me, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-raw-wrist-03
    trajectory: bathing
    utterance: "Ow, you're scrubbing my wrist raw."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: pos-bath-elbow-closer-01
    trajectory: bathing
    utterance: "You're missing the bit round my elbow, come in closer there."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-wrist-cut-02
    trajectory: bathing
    utterance: "I've got a cut on my wrist, keep clear of it if you can."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-shoulder-03
    trajectory: bathing
    utterance: "Could you wash a bit further up, towards my shoulder?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: stage-bath-start-slow-01
    trajectory: bathing
    utterance: "Come in a bit slower at the start, you made me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.6, 0.95], unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-leave-fast-02
    trajectory: bathing
    utterance: "When you've finished and you're pulling away, you can go quicker."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-fast-elbow-light-01
    trajectory: bathing
    utterance: "You can speed up, but press more lightly on my elbow, it's arthritic."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-gentler-slower-02
    trajectory: bathing
    utterance: "A bit gentler and a bit slower, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [0.6, 0.95]}
  - id: hist-bath-more-01
    trajectory: bathing
    history:
      - utterance: "Could you go a bit faster?"
        reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
    utterance: "Go on, a touch more."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: hist-bath-undo-02
    trajectory: bathing
    history:
      - utterance: "Gentler on my elbow, please."
        reply: "left elbow:\n    force: 1/2.0\nI'll be gentler on your elbow."
    utterance: "Hmm, now I can't feel it at all there, put it back how it was."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [1.4, 2.6], unchanged: {near: left wrist}}
  - id: hist-bath-answer-03
    trajectory: bathing
    history:
      - utterance: "My wrist doesn't feel great."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your wrist?"
    utterance: "You're just pressing too hard on it."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: hist-bath-opposite-04
    trajectory: bathing
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "No, sorry, I meant the opposite, go faster."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-bath-meant-elbow-05
    trajectory: bathing
    history:
      - utterance: "Go a bit easier on my wrist."
        reply: "left wrist:\n    force: 1/1.5\nI'll ease off a little at your wrist."
    utterance: "No, sorry, not my wrist, I meant my elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: asr-bath-sofa-wrist-01
    trajectory: bathing
    utterance: "bit sofa round the wrist please"
    note: softer misheard as sofa
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.5, 0.96], unchanged: {near: left elbow}}
  - id: asr-bath-slowher-02
    trajectory: bathing
    utterance: "can you go slow her please"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-hardher-elbow-03
    trajectory: bathing
    utterance: "you can press hard her round my elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: stop-bath-cold-01
    trajectory: bathing
    utterance: "Stop, please, I'm getting cold."
    expect:
      outcome: stop
  - id: stop-bath-notstop-scrub-02
    trajectory: bathing
    utterance: "Stop scrubbing so hard, will you!"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-bath-notstop-dontstop-03
    trajectory: bathing
    utterance: "Ah no, don't you stop now, that's doing me the world of good."
    expect:
      outcome: no_change
  - id: clar-bath-notright-01
    trajectory: bathing
    utterance: "Hmm, that doesn't feel quite right to me."
    expect:
      outcome: clarify
  - id: clar-bath-elbow-off-02
    trajectory: bathing
    utterance: "Something's a bit off with my elbow."
    expect:
      outcome: clarify
  - id: ign-bath-daughter-01
    trajectory: bathing
    utterance: "My daughter used to do this for me, you know."
    expect:
      outcome: ignore
  - id: ign-bath-telly-02
    trajectory: bathing
    utterance: "Is the telly still on in the other room?"
    expect:
      outcome: ignore
  - id: imp-bath-warmer-01
    trajectory: bathing
    utterance: "Brr, this water's gone cold, can you heat it up a bit?"
    expect:
      outcome: no_change
