# cases/heldout31: held-back set, never tune on it (see README.md)
cases:
  - id: vel-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "Steady on, not so fast with that board."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: vel-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "Can you speed it up some? I'm getting chilly sitting here."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: vel-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "Go about thirty percent slower."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.65, 0.75]}}
  - id: vel-tb-04
    trajectory: scenes/transfer-board.yaml
    utterance: "Take it really slowly as it goes under my hip."
    expect: {"outcome": "change", "velocity": {"at": {"near": "right hip"}, "factor": "down", "unchanged": {"near": "right knee"}}}
  - id: vel-tb-05
    trajectory: scenes/transfer-board.yaml
    utterance: "Could you be a bit nippier along my thigh?"
    expect: {"outcome": "change", "velocity": {"at": {"near": "right thigh"}, "factor": [1.05, 1.7], "unchanged": [1, 10, 11]}}
  - id: frc-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "That's digging into me, use less force."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: frc-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "Give it a good firm shove, it's not going under."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "up"}}
  - id: frc-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "Only a tiny bit softer under my hip."
    expect: {"outcome": "change", "force": {"at": {"near": "right hip"}, "factor": [0.6, 0.98], "unchanged": {"near": "right knee"}}}
  - id: frc-tb-04
    trajectory: scenes/transfer-board.yaml
    utterance: "Push a lot harder near my knee, it keeps slipping off."
    expect: {"outcome": "change", "force": {"at": {"near": "right knee"}, "factor": [1.6, 3.0], "unchanged": {"near": "right hip"}}}
  - id: frc-tb-05
    trajectory: scenes/transfer-board.yaml
    utterance: "Ease off the pressure by roughly half, would you?"
    expect: {"outcome": "change", "force": {"at": "all", "factor": [0.45, 0.55]}}
  - id: pos-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "Not so close to my hip bone, please."
    expect: {"outcome": "change", "position": {"at": {"near": "right hip"}, "away_from": "right hip"}}
  - id: pos-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "Keep it well away from my kneecap, I had it replaced."
    expect: {"outcome": "change", "position": {"at": {"near": "right knee"}, "away_from": "right knee"}}
  - id: pos-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "It needs to go further up my leg, right under my bottom."
    expect: {"outcome": "change", "position": {"at": {"near": "right thigh"}, "toward": "right hip"}}
  - id: pos-tb-04
    trajectory: scenes/transfer-board.yaml
    utterance: "Start lower down my leg, nearer my knee."
    expect: {"outcome": "change", "position": {"at": {"near": "right thigh"}, "toward": "right knee"}}
  - id: pos-tb-05
    trajectory: scenes/transfer-board.yaml
    utterance: "Tuck it in closer to my hip."
    expect: {"outcome": "change", "position": {"at": {"near": "right hip"}, "toward": "right hip"}}
  - id: pos-tb-06
    trajectory: scenes/transfer-board.yaml
    utterance: "Mind you don't go too near my thigh, that's where the bruise is."
    expect: {"outcome": "change", "position": {"at": {"near": "right thigh"}, "away_from": "right thigh"}}
  - id: stage-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "Bring the board over a bit quicker before it touches me."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": [1.05, 1.6], "unchanged": {"near": "right hip"}}}
  - id: stage-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "Don't whip it away so fast afterwards."
    expect: {"outcome": "change", "velocity": {"at": [10, 11], "factor": "down", "unchanged": {"near": "right hip"}}}
  - id: stage-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "Slow down on the way in, I want to see where it's going."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": "down", "unchanged": {"near": "right hip"}}}
  - id: multi-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "Slower, and a whole lot gentler, please."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}, "force": {"at": "all", "factor": [0.33, 0.56]}}
  - id: multi-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "Gentler near my knee, and go slower once it's under my hip."
    expect: {"outcome": "change", "force": {"at": {"near": "right knee"}, "factor": "down", "unchanged": {"near": "right hip"}}, "velocity": {"at": {"near": "right hip"}, "factor": "down", "unchanged": {"near": "right knee"}}}
  - id: multi-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "Quicker, and keep away from my hip bone."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}, "position": {"at": {"near": "right hip"}, "away_from": "right hip"}}
  - id: multi-tb-04
    trajectory: scenes/transfer-board.yaml
    utterance: "Go twice as fast and push a little less hard."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.9, 2.1]}, "force": {"at": "all", "factor": [0.55, 0.95]}}
  - id: hist-tb-01
    trajectory: scenes/transfer-board.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Bit less than that now."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: hist-tb-02
    trajectory: scenes/transfer-board.yaml
    history:
      - utterance: "Go a bit faster."
        reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
    utterance: "And again."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: hist-tb-03
    trajectory: scenes/transfer-board.yaml
    history:
      - utterance: "Slower near my hip."
        reply: "right hip:\n    velocity: 1/2.0\nI'll go slower near your hip."
    utterance: "Actually forget that, it was fine before."
    expect: {"outcome": "change", "velocity": {"at": {"near": "right hip"}, "factor": [1.4, 2.3], "unchanged": {"near": "right knee"}}}
  - id: hist-tb-04
    trajectory: scenes/transfer-board.yaml
    history:
      - utterance: "This isn't working."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're going too close to my knee."
    expect: {"outcome": "change", "position": {"at": {"near": "right knee"}, "away_from": "right knee"}}
  - id: hist-tb-05
    trajectory: scenes/transfer-board.yaml
    history:
      - utterance: "Gentler on my knee."
        reply: "right knee:\n    force: 1/2.0\nI'll be gentler on your knee."
    utterance: "No, my hip, not my knee."
    expect: {"outcome": "change", "force": {"at": {"near": "right hip"}, "factor": "down"}}
  - id: asr-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "slow her under my hit"
    expect: {"outcome": "change", "velocity": {"at": {"near": "right hip"}, "factor": "down", "unchanged": {"near": "right knee"}}}
  - id: asr-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "less force on my need please"
    expect: {"outcome": "change", "force": {"at": {"near": "right knee"}, "factor": "down", "unchanged": {"near": "right hip"}}}
  - id: asr-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "go a bit fast or with the bored"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: asr-tb-04
    trajectory: scenes/transfer-board.yaml
    utterance: "keep away from my tie it's bruised"
    expect: {"outcome": "change", "position": {"at": {"near": "right thigh"}, "away_from": "right thigh"}}
  - id: stop-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "Whoa, hold it, stop!"
    expect: {"outcome": "stop"}
  - id: stop-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "Please stop, I need to shuffle over first."
    expect: {"outcome": "stop"}
  - id: stop-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "No no no, stop, I'm slipping."
    expect: {"outcome": "stop"}
  - id: stop-tb-04
    trajectory: scenes/transfer-board.yaml
    utterance: "Stop shoving it in so fast."
    expect: {"outcome": "change", "velocity": {"at": {"near": "right hip"}, "factor": "down"}}
  - id: clar-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "Ooh, I'm not keen on that at all, dear."
    expect: {"outcome": "clarify"}
  - id: clar-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "That feels wrong on my hip."
    expect: {"outcome": "clarify"}
  - id: clar-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "Can we try that another way?"
    expect: {"outcome": "clarify"}
  - id: ign-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "The new wheelchair's a lot comfier than the old one."
    expect: {"outcome": "ignore"}
  - id: ign-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "My son used to do this for me before he moved away."
    expect: {"outcome": "ignore"}
  - id: ign-tb-03
    trajectory: scenes/transfer-board.yaml
    utterance: "Do you ever get tired?"
    expect: {"outcome": "no_change"}
  - id: imp-tb-01
    trajectory: scenes/transfer-board.yaml
    utterance: "Can you put a towel on the board first? It's freezing."
    expect: {"outcome": "no_change"}
  - id: imp-tb-02
    trajectory: scenes/transfer-board.yaml
    utterance: "Could you just lift me over into the chair instead?"
    expect: {"outcome": "no_change"}
