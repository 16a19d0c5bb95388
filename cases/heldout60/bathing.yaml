# cases/heldout60: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-pace-01
    trajectory: bathing
    note: "voice: Bev"
    utterance: "Oh, you can pick up the pace a little, sweetie, I'm not made of glass."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-bath-half-02
    trajectory: bathing
    note: "voice: Marcus"
    utterance: "Cut the speed by half."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-bath-doon-03
    trajectory: bathing
    note: "voice: Aggie"
    utterance: "Ye're fair fleein' along there, hen, slow it doon a good bit."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.7]}
  - id: frc-bath-raw-01
    trajectory: bathing
    note: "voice: Lorna"
    utterance: "Dad says you're scrubbing him raw, can you go a lot lighter?"
    expect:
      outcome: change
      force: {at: [3, 4, 7, 8, 11, 12, 15, 16], factor: [0.33, 0.56]}
  - id: frc-bath-touch-02
    trajectory: bathing
    note: "voice: Oliver"
    utterance: "Erm, I think perhaps you could press a touch harder? It doesn't feel like it's really getting me clean, if that makes sense."
    expect:
      outcome: change
      force: {at: [3, 4, 7, 8, 11, 12, 15, 16], factor: [1.05, 1.6]}
  - id: frc-bath-elbow-03
    trajectory: bathing
    note: "voice: Bev"
    utterance: "Right around the elbow it's kinda tender, go easier on the pressure there."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: pos-bath-bony-01
    trajectory: bathing
    note: "voice: Aggie"
    utterance: "Come in a wee bit closer tae my elbow, ye're missin' the bony bit."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-clearance-02
    trajectory: bathing
    note: "voice: Marcus"
    utterance: "Increase clearance from the wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-shoulder-03
    trajectory: bathing
    note: "voice: Bev"
    utterance: "Could you wash further up my arm, past the elbow, toward my shoulder? That part never gets done."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: stage-bath-approach-01
    trajectory: bathing
    note: "voice: Oliver"
    utterance: "Would you mind coming toward me a bit more slowly at the beginning? It's a little startling."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-retreat-02
    trajectory: bathing
    note: "voice: Marcus"
    utterance: "Retreat phase: double the speed."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: [1.8, 2.2], unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-onskin-03
    trajectory: bathing
    note: "voice: Lorna"
    utterance: "He's happy with how quick you move in the air, it's just when the cloth is actually on his skin, slow that bit down."
    expect:
      outcome: change
      velocity: {at: [3, 4, 7, 8, 11, 12, 15, 16], factor: down, unchanged: [1, 18, 19]}
  - id: multi-bath-tickles-01
    trajectory: bathing
    note: "voice: Bev"
    utterance: "Slow down some and press a bit harder, honey, it tickles."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: [3, 4, 7, 8, 11, 12, 15, 16], factor: up}
  - id: multi-bath-mindelbow-02
    trajectory: bathing
    note: "voice: Aggie"
    utterance: "Go a bit quicker overall, but mind my elbow, dinnae press sae hard there."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-softer-01
    trajectory: bathing
    note: "voice: Oliver"
    history:
      - utterance: "Could you be gentler on my elbow?"
        reply: "left elbow:\n    force: 1/2.0\nI'll be gentler at your elbow."
    utterance: "Sorry, even a little softer than that, if you can?"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-revert-02
    trajectory: bathing
    note: "voice: Marcus"
    history:
      - utterance: "Increase force."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Revert. Previous force was fine."
    expect:
      outcome: change
      force: {at: [3, 4, 7, 8, 11, 12, 15, 16], factor: [0.45, 0.55]}
  - id: hist-bath-answer-03
    trajectory: bathing
    note: "voice: Lorna"
    history:
      - utterance: "He says it feels funny."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Just the speed, he finds it too much."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-bath-meant-04
    trajectory: bathing
    note: "voice: Aggie"
    history:
      - utterance: "Slow doon at my wrist, hen."
        reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down at your wrist."
    utterance: "Naw, no ma wrist, I meant ma elbow."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down}
  - id: asr-bath-risk-01
    trajectory: bathing
    note: "voice: ASR"
    utterance: "less press sure on my risk please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-slowwere-02
    trajectory: bathing
    note: "voice: ASR"
    utterance: "could you go a tad slow were"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-bath-elbow-03
    trajectory: bathing
    note: "voice: ASR"
    utterance: "closer to the el bow your missing it"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: stop-bath-sneeze-01
    trajectory: bathing
    note: "voice: Bev"
    utterance: "Whoa whoa, stop, stop, I need to sneeze!"
    expect:
      outcome: stop
  - id: stop-bath-moment-02
    trajectory: bathing
    note: "voice: Oliver"
    utterance: "Oh, sorry, could you stop just a moment? I've an itch on my nose."
    expect:
      outcome: stop
  - id: stop-bath-pot-03
    trajectory: bathing
    note: "voice: Aggie"
    utterance: "Stop scrubbin' sae hard, hen, I'm no a dirty pot."
    expect:
      outcome: change
      force: {at: [3, 4, 7, 8, 11, 12, 15, 16], factor: down}
  - id: clar-bath-sitting-01
    trajectory: bathing
    note: "voice: Bev"
    utterance: "Hmm, I don't know, something about that isn't sitting right with me."
    expect:
      outcome: clarify
  - id: clar-bath-face-02
    trajectory: bathing
    note: "voice: Lorna"
    utterance: "He's pulling a face at his elbow, I'm not sure what's bothering him."
    expect:
      outcome: clarify
  - id: ign-bath-jean-01
    trajectory: bathing
    note: "voice: Aggie"
    utterance: "My sister Jean used tae have a wee dug just like the one on the telly."
    expect:
      outcome: ignore
  - id: ign-bath-mailman-02
    trajectory: bathing
    note: "voice: Bev"
    utterance: "Oh, is that the mailman? I think I heard the door."
    expect:
      outcome: ignore
  - id: imp-bath-knee-01
    trajectory: bathing
    note: "voice: Oliver"
    utterance: "Could you do my right knee after this, if it's no bother?"
    expect:
      outcome: no_change
