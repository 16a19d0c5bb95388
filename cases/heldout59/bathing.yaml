# cases/heldout59: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-slow-idiom-01
    trajectory: bathing
    note: "voice: Maggie"
    utterance: "Eeh, you're going at it like a bull at a gate, love, slow it down a fair bit."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: vel-bath-percent-02
    trajectory: bathing
    note: "voice: Dev"
    utterance: "Increase wipe speed twenty percent across the board."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.15, 1.25]}}
  - id: vel-bath-elbow-steadier-03
    trajectory: bathing
    note: "voice: Gerald"
    utterance: "When you get up round the elbow you could take it a bit steadier, it's a bony old joint, that."
    expect: {"outcome": "change", "velocity": {"at": {"near": "left elbow"}, "factor": [0.6, 0.95], "unchanged": {"near": "left wrist"}}}
  - id: frc-bath-carer-lighter-01
    trajectory: bathing
    note: "voice: Rosa"
    utterance: "Mum's skin is ever so thin and she bruises easily, so go a lot lighter with the cloth, please."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [0.33, 0.56]}}
  - id: frc-bath-hedge-firmer-02
    trajectory: bathing
    note: "voice: Priya"
    utterance: "Um, I think maybe it could be a little firmer? I can barely feel it, sorry."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.05, 1.6]}}
  - id: frc-bath-wrist-half-03
    trajectory: bathing
    note: "voice: Dev"
    utterance: "Cut contact force at the wrist by half. Leave the elbow as is."
    expect: {"outcome": "change", "force": {"at": {"near": "left wrist"}, "factor": [0.45, 0.6], "unchanged": {"near": "left elbow"}}}
  - id: frc-bath-elbow-muck-04
    trajectory: bathing
    note: "voice: Gerald"
    utterance: "Round the elbow you could really put your back into it, that's where all the muck collects after a day in the garden."
    expect: {"outcome": "change", "force": {"at": {"near": "left elbow"}, "factor": "up", "unchanged": {"near": "left wrist"}}}
  - id: pos-bath-away-elbow-01
    trajectory: bathing
    note: "voice: Maggie"
    utterance: "Don't come right up to me elbow, love, it's been giving me gyp all week."
    expect: {"outcome": "change", "position": {"at": {"near": "left elbow"}, "away_from": "left elbow"}}
  - id: pos-bath-up-above-elbow-02
    trajectory: bathing
    note: "voice: Gerald"
    utterance: "Could you carry on a bit further up my arm each time? The bit above the elbow never gets a look in."
    expect: {"outcome": "change", "position": {"at": {"near": "left elbow"}, "toward": "left shoulder"}}
  - id: pos-bath-down-wrist-03
    trajectory: bathing
    note: "voice: Dev"
    utterance: "Shift the stroke down the arm, toward the wrist end."
    expect: {"outcome": "change", "position": {"at": {"near": "left elbow"}, "toward": "left wrist"}}
  - id: stage-bath-home-quick-01
    trajectory: bathing
    note: "voice: Gerald"
    utterance: "When you're lifting off and heading home at the end, there's no need to dawdle, you can whizz back."
    expect: {"outcome": "change", "velocity": {"at": [18, 19], "factor": "up", "unchanged": {"near": "left wrist"}}}
  - id: stage-bath-start-gentle-02
    trajectory: bathing
    note: "voice: Priya"
    utterance: "Could you maybe come in a bit more slowly at the very start, before the cloth touches me? It makes me jump a little."
    expect: {"outcome": "change", "velocity": {"at": [2], "factor": [0.6, 0.95], "unchanged": {"near": "left elbow"}}}
  - id: multi-bath-doorstep-01
    trajectory: bathing
    note: "voice: Maggie"
    utterance: "Slow down and go easier on me, you're not scrubbing a doorstep."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}, "force": {"at": "all", "factor": "down"}}
  - id: multi-bath-speed-soft-wrist-02
    trajectory: bathing
    note: "voice: Dev"
    utterance: "Speed up overall, but softer contact on the wrist."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}, "force": {"at": {"near": "left wrist"}, "factor": "down", "unchanged": {"near": "left elbow"}}}
  - id: hist-bath-more-off-01
    trajectory: bathing
    note: "voice: Maggie"
    history:
      - utterance: "It's a bit heavy-handed."
        reply: "global:\n    force: 1/1.5\nI'm pressing a little more gently."
    utterance: "Still too heavy, love, take a bit more off."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: hist-bath-undo-02
    trajectory: bathing
    note: "voice: Priya"
    history:
      - utterance: "Faster please."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Oh, sorry, actually that's a little too quick now, could you put it back how it was?"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.45, 0.8]}}
  - id: hist-bath-meant-elbow-03
    trajectory: bathing
    note: "voice: Rosa"
    history:
      - utterance: "Gentler on her wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "No, sorry, she meant the elbow, not the wrist, the wrist was fine."
    expect: {"outcome": "change", "force": {"at": {"near": "left elbow"}, "factor": "down"}}
  - id: hist-bath-clar-answer-04
    trajectory: bathing
    note: "voice: Gerald"
    history:
      - utterance: "Ooh, I don't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's the speed, it's whizzing up and down my arm like a fiddler's elbow, slow it right down."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.33, 0.56]}}
  - id: asr-bath-light-her-01
    trajectory: bathing
    note: "voice: Tom"
    utterance: "can you press light her round my elbow"
    expect: {"outcome": "change", "force": {"at": {"near": "left elbow"}, "factor": "down", "unchanged": {"near": "left wrist"}}}
  - id: asr-bath-slowed-rushing-02
    trajectory: bathing
    note: "voice: Tom"
    utterance: "slowed down a bit your rushing me"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.5, 0.95]}}
  - id: asr-bath-firm-or-rest-03
    trajectory: bathing
    note: "voice: Tom"
    utterance: "could you be a bit firm or on my rest"
    expect: {"outcome": "change", "force": {"at": {"near": "left wrist"}, "factor": [1.05, 1.6]}}
  - id: stop-bath-stinging-01
    trajectory: bathing
    note: "voice: Maggie"
    utterance: "Ooh, stop, stop, that's stinging me!"
    expect: {"outcome": "stop"}
  - id: stop-bath-halt-now-02
    trajectory: bathing
    note: "voice: Dev"
    utterance: "Stop the arm right now."
    expect: {"outcome": "stop"}
  - id: stop-bath-not-timid-03
    trajectory: bathing
    note: "voice: Gerald"
    utterance: "Stop being so timid with that flannel, I'm not made of glass."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "up"}}
  - id: clar-bath-not-right-01
    trajectory: bathing
    note: "voice: Priya"
    utterance: "Hmm, I'm not sure, something about that doesn't feel quite right?"
    expect: {"outcome": "clarify"}
  - id: clar-bath-face-elbow-02
    trajectory: bathing
    note: "voice: Rosa"
    utterance: "She's pulling a face every time you get to the elbow bit."
    expect: {"outcome": "clarify"}
  - id: ign-bath-jean-01
    trajectory: bathing
    note: "voice: Gerald"
    utterance: "Our Jean used to do this for me before her hip went, forty-one years we've been married."
    expect: {"outcome": "ignore"}
  - id: ign-bath-postman-02
    trajectory: bathing
    note: "voice: Maggie"
    utterance: "Is that the postman at the door? I'm expecting a parcel from our Karen."
    expect: {"outcome": "ignore"}
  - id: imp-bath-feet-01
    trajectory: bathing
    note: "voice: Rosa"
    utterance: "Could you do her feet while you're at it? They've not been washed in days."
    expect: {"outcome": "no_change"}
