# cases/heldout33: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: bathing. Contact waypoints: 3,7,11,15 (wrist), 4,8,12,16 (elbow).
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-bath-slower-way-01
    trajectory: bathing
    utterance: "Oh my goodness, honey, you're going so fast I can barely keep up, could you slow it way down for me?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-bath-percent-02
    trajectory: bathing
    utterance: "Reduce speed twenty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.75, 0.85]}
  - id: vel-bath-smidge-faster-03
    trajectory: bathing
    utterance: "I wonder, would it be alright to perhaps speed up just a smidge? If that's okay."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-bath-elbow-faster-04
    trajectory: bathing
    utterance: "She says you're dawdling round her elbow, can you pick up the pace there?"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  # ---------------------------------------------------------------- force
  - id: frc-bath-wrist-easier-01
    trajectory: bathing
    utterance: "Och, that's awful hard on ma wrist, go easier there, would ye?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-elbow-grease-02
    trajectory: bathing
    utterance: "You know, I like a good scrub, you could really put some elbow grease into it, I won't break!"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-half-03
    trajectory: bathing
    utterance: "Contact force to fifty percent."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  # ---------------------------------------------------------------- position
  - id: pos-bath-away-wrist-01
    trajectory: bathing
    utterance: "Sorry, um, I think maybe you could keep the cloth a little bit further away from my wrist? It's a bit tender."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-up-shoulder-02
    trajectory: bathing
    utterance: "Can you carry on further up, towards his shoulder?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-closer-elbow-03
    trajectory: bathing
    utterance: "Come in a wee bit closer tae ma elbow, hen, ye're missin' it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  # ---------------------------------------------------------------- stage
  - id: stage-bath-leaving-faster-01
    trajectory: bathing
    utterance: "When you're finished and heading back at the end, you can zip along faster, no need to be careful then."
    expect:
      outcome: change
      velocity: {at: [18], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-start-slower-02
    trajectory: bathing
    utterance: "Would you mind, er, coming toward me a bit more slowly at the very start? It makes me jump a little."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  # ---------------------------------------------------------------- multi
  - id: multi-bath-both-half-01
    trajectory: bathing
    utterance: "Speed and pressure, each down by half."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
      force: {at: all, factor: [0.45, 0.55]}
  - id: multi-bath-faster-gentle-elbow-02
    trajectory: bathing
    utterance: "Go on and speed it up a bit overall, sweetie, but be gentle on my elbow, it's my arthritis."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-slow-ease-03
    trajectory: bathing
    utterance: "Ye're scrubbin' too hard an' too quick, slow doon an' ease aff a wee bit."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  # ---------------------------------------------------------------- history
  - id: hist-bath-touch-slower-01
    trajectory: bathing
    history:
      - utterance: "Could you go slower?"
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Hmm, actually, maybe just a touch slower still, if you don't mind?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
  - id: hist-bath-meant-wrist-02
    trajectory: bathing
    history:
      - utterance: "He'd like more pressure on his elbow."
        reply: "left elbow:\n    force: 2.0\nI'm pressing harder at his elbow."
    utterance: "No, sorry, it's his wrist he meant, not the elbow."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: up}
  - id: hist-bath-put-back-03
    trajectory: bathing
    history:
      - utterance: "You're going too fast."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
    utterance: "Oh shoot, no, that's worse, put it back how it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 2.2]}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-bath-gentle-wrist-01
    trajectory: bathing
    utterance: "go a bit jen tell on the risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.5, 0.95], unchanged: {near: left elbow}}
  - id: asr-bath-slower-02
    trajectory: bathing
    utterance: "slow her please its to quick"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-harder-elbow-03
    trajectory: bathing
    utterance: "could you press hard her around the elbow bit"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  # ---------------------------------------------------------------- stop
  - id: stop-bath-stop-stop-01
    trajectory: bathing
    utterance: "Stop, stop! That's enough noo."
    expect:
      outcome: stop
  - id: stop-bath-please-moment-02
    trajectory: bathing
    utterance: "Oh, sorry, could you please stop? I need a moment."
    expect:
      outcome: stop
  - id: stop-bath-not-stop-rubbing-03
    trajectory: bathing
    utterance: "Could you stop rubbing so hard right on my wrist bone, honey?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  # ---------------------------------------------------------------- clarify
  - id: clar-bath-unsure-01
    trajectory: bathing
    utterance: "Hmm. I'm not sure that's quite... hmm."
    expect:
      outcome: clarify
  - id: clar-bath-elbow-face-02
    trajectory: bathing
    utterance: "He's pulling a face, something about his elbow isn't right."
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- ignore
  - id: ign-bath-plumber-01
    trajectory: bathing
    utterance: "Did I ever tell you my late husband was a plumber? Forty-two years."
    expect:
      outcome: ignore
  - id: ign-bath-dreich-02
    trajectory: bathing
    utterance: "Aye, it's a dreich day oot there the day."
    expect:
      outcome: ignore
  # ---------------------------------------------------------------- impossible
  - id: imp-bath-warm-water-01
    trajectory: bathing
    utterance: "The water's freezin', can ye no warm it up a bit?"
    expect:
      outcome: no_change
