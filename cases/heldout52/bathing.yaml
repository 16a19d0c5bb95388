# cases/heldout52: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-slower-01
    note: "voice: edna"
    trajectory: bathing
    utterance: "Eh, steady on, love, you're going ever so fast."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-percent-02
    note: "voice: raj"
    trajectory: bathing
    utterance: "Take the speed up by a fifth."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.16, 1.24]}
  - id: vel-bath-muchfaster-03
    note: "voice: gloria"
    trajectory: bathing
    utterance: "You know what, you could honestly go a whole lot quicker than this, I'm not made of glass!"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-bath-elbow-04
    note: "voice: neil"
    trajectory: bathing
    utterance: "Sorry, would it be alright to go just a tiny bit slower around my elbow? If that's okay."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: [0.6, 0.97], unchanged: {near: left wrist}}
  - id: frc-bath-carer-01
    note: "voice: mel"
    trajectory: bathing
    utterance: "She says you're scrubbing a bit too hard, can you ease off a little for her?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-bath-double-02
    note: "voice: raj"
    trajectory: bathing
    utterance: "Elbow pass: twice the contact force."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [1.7, 2.1], unchanged: {near: left wrist}}
  - id: frc-bath-firmer-03
    note: "voice: edna"
    trajectory: bathing
    utterance: "Tha can press a bit firmer, love, I'll not break."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-bath-wrist-04
    note: "voice: gloria"
    trajectory: bathing
    utterance: "Ooh, that's way too rough on my wrist, honey, it's been sore ever since my fall."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.3, 0.62], unchanged: {near: left elbow}}
  - id: pos-bath-upfromwrist-01
    note: "voice: neil"
    trajectory: bathing
    utterance: "Um, when you're down at my wrist, could you maybe start a bit further up my arm?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-bath-awaywrist-02
    note: "voice: mel"
    trajectory: bathing
    utterance: "Mum doesn't like it right on the wrist bone, keep a bit away from her wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-notsofarup-03
    note: "voice: edna"
    trajectory: bathing
    utterance: "Don't go quite so far up toward me elbow, it's tender up there."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: stage-bath-return-01
    note: "voice: gloria"
    trajectory: bathing
    utterance: "Once you've finished and you're heading back to where you started, feel free to speed right up."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-approach-02
    note: "voice: raj"
    trajectory: bathing
    utterance: "Approach phase at half speed."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.47, 0.53], unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-slowsoft-01
    note: "voice: edna"
    trajectory: bathing
    utterance: "Slow down a touch and go a bit softer, there's a good lad."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-bath-fastelbow-02
    note: "voice: gloria"
    trajectory: bathing
    utterance: "Could you speed it up some, but lighten up on my elbow? It's my arthritis, you see."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-alittlemore-01
    note: "voice: neil"
    trajectory: bathing
    history:
      - utterance: "Could you go a bit slower, please?"
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Hmm, sorry, maybe just a little more than that?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
  - id: hist-bath-putback-02
    note: "voice: mel"
    trajectory: bathing
    history:
      - utterance: "Mum says you can press harder on her wrist."
        reply: "left wrist:\n    force: 2.0\nI'm pressing harder at her wrist."
    utterance: "Oh no, that's hurting her, put it back how it was."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.4, 0.7], unchanged: {near: left elbow}}
  - id: hist-bath-answer-03
    note: "voice: raj"
    trajectory: bathing
    history:
      - utterance: "Elbow feels off."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your elbow?"
    utterance: "Too much pressure there."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: asr-bath-risk-01
    note: "voice: okafor"
    trajectory: bathing
    utterance: "please press a bit hard her on my risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.03, 1.7], unchanged: {near: left elbow}}
  - id: asr-bath-slowher-02
    note: "voice: okafor"
    trajectory: bathing
    utterance: "can you go slow her round the elbow"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: asr-bath-twofast-03
    note: "voice: okafor"
    trajectory: bathing
    utterance: "ease up a bit that's two fast"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.95]}
  - id: stop-bath-sneeze-01
    note: "voice: gloria"
    trajectory: bathing
    utterance: "Oh gosh, hang on, stop, I think I'm going to sneeze!"
    expect:
      outcome: stop
  - id: stop-bath-moment-02
    note: "voice: neil"
    trajectory: bathing
    utterance: "Sorry, sorry, can you stop just for a sec? My nose is itching."
    expect:
      outcome: stop
  - id: stop-bath-notastop-03
    note: "voice: edna"
    trajectory: bathing
    utterance: "Stop scrubbing me elbow so hard, it's red raw."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: clar-bath-notright-01
    note: "voice: neil"
    trajectory: bathing
    utterance: "Hmm, I'm not sure that's quite right, actually."
    expect:
      outcome: clarify
  - id: clar-bath-face-02
    note: "voice: mel"
    trajectory: bathing
    utterance: "She's pulling a face whenever you get to her wrist."
    expect:
      outcome: clarify
  - id: ign-bath-wedding-01
    note: "voice: gloria"
    trajectory: bathing
    utterance: "My grandson's getting married in June, did I tell you? Lovely girl."
    expect:
      outcome: ignore
  - id: ign-bath-chilly-02
    note: "voice: edna"
    trajectory: bathing
    utterance: "By 'eck, it's parky in here this morning."
    expect:
      outcome: no_change
  - id: imp-bath-feet-01
    note: "voice: mel"
    trajectory: bathing
    utterance: "Could you do her feet as well while you're at it?"
    expect:
      outcome: no_change
