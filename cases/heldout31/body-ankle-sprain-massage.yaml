# cases/heldout31: held-back set, never tune on it (see README.md)
cases:
  - id: vel-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Ooh, could you take it a bit steadier? It's rushing me a bit."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.55, 0.95]}}
  - id: vel-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "You can get a move on, love, I won't break."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: vel-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Half the speed would be about right for me."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.45, 0.55]}}
  - id: vel-ank-04
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Slow right down when you go over the ankle bone."
    expect: {"outcome": "change", "velocity": {"at": {"near": "right ankle"}, "factor": "down", "unchanged": {"near": "right knee"}}}
  - id: vel-ank-05
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Honestly, it's like watching paint dry. Loads quicker than this."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.8, 3.0]}}
  - id: frc-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Press a little firmer, would you?"
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.05, 1.6]}}
  - id: frc-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Ow. That's heavy-handed. Lighter."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: frc-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Much softer over my ankle, it's still really swollen."
    expect: {"outcome": "change", "force": {"at": {"near": "right ankle"}, "factor": [0.33, 0.56], "unchanged": {"near": "right knee"}}}
  - id: frc-ank-04
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "You could dig in a bit more along the shin, that part's not sore."
    expect: {"outcome": "change", "force": {"at": {"near": "right shin"}, "factor": [1.05, 1.7], "unchanged": {"near": "right foot"}}}
  - id: frc-ank-05
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Try about twice the pressure."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.9, 2.1]}}
  - id: pos-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Don't go so near my toes, they're ticklish."
    expect: {"outcome": "change", "position": {"at": {"closest": "right toes", "count": 3}, "away_from": "right toes"}}
  - id: pos-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Keep off the knobbly bit of my ankle if you can, it's tender."
    expect: {"outcome": "change", "position": {"at": {"near": "right ankle"}, "away_from": "right ankle"}}
  - id: pos-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Work a bit more up towards the knee."
    expect: {"outcome": "change", "position": {"at": {"near": "right shin"}, "toward": "right knee"}}
  - id: pos-ank-04
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Can you go further down, nearer my toes?"
    expect: {"outcome": "change", "position": {"at": {"near": "right foot"}, "toward": "right toes"}}
  - id: pos-ank-05
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Nudge it over to the left a touch, would you."
    expect: {"outcome": "change", "position": {"at": {"near": "right shin"}, "direction": "left"}}
  - id: pos-ank-06
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "You keep drifting onto the outside of my leg, bring it in towards the inside a bit."
    expect: {"outcome": "change", "position": {"at": {"near": "right shin"}, "direction": "left"}}
  - id: stage-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Come down onto my foot more slowly, you made me jump."
    expect: {"outcome": "change", "velocity": {"at": [2], "factor": "down", "unchanged": {"near": "right knee"}}}
  - id: stage-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Once you're done you can whizz off as quick as you like."
    expect: {"outcome": "change", "velocity": {"at": [20, 21], "factor": "up", "unchanged": {"near": "right foot"}}}
  - id: stage-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Hurry up on the way over, it's the massage itself I want slow."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": "up", "unchanged": {"near": "right ankle"}}}
  - id: multi-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Slow down and ease off a little."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}, "force": {"at": "all", "factor": [0.55, 0.95]}}
  - id: multi-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Firmer on the shin, but go slower over the ankle."
    expect: {"outcome": "change", "force": {"at": {"near": "right shin"}, "factor": "up", "unchanged": {"near": "right foot"}}, "velocity": {"at": {"near": "right ankle"}, "factor": "down", "unchanged": {"near": "right knee"}}}
  - id: multi-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "A bit more to the right, and a bit quicker as well."
    expect: {"outcome": "change", "position": {"at": {"near": "right shin"}, "direction": "right"}, "velocity": {"at": "all", "factor": [1.05, 1.6]}}
  - id: multi-ank-04
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Gentler on the top of my foot, and carry on further up towards the knee."
    expect: {"outcome": "change", "force": {"at": {"near": "right foot"}, "factor": "down", "unchanged": {"near": "right knee"}}, "position": {"at": {"near": "right shin"}, "toward": "right knee"}}
  - id: hist-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    history:
      - utterance: "Slower, please."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Just a touch more."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: hist-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    history:
      - utterance: "Press harder on my ankle."
        reply: "right ankle:\n    force: 2.0\nI'll press harder on your ankle."
    utterance: "Ooh no, that's worse, put the pressure back how it was."
    expect: {"outcome": "change", "force": {"at": {"near": "right ankle"}, "factor": [0.4, 0.7], "unchanged": {"near": "right knee"}}}
  - id: hist-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    history:
      - utterance: "Move over to the left a bit."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "No, you've gone the wrong way, other direction."
    expect: {"outcome": "change", "position": {"at": {"near": "right shin"}, "direction": "right"}}
  - id: hist-ank-04
    trajectory: scenes/ankle-sprain-massage.yaml
    history:
      - utterance: "Hmm, that's not quite right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's a bit too much pressure on my shin, that's all."
    expect: {"outcome": "change", "force": {"at": {"near": "right shin"}, "factor": "down", "unchanged": {"near": "right foot"}}}
  - id: hist-ank-05
    trajectory: scenes/ankle-sprain-massage.yaml
    history:
      - utterance: "Gentler on my foot, please."
        reply: "right foot:\n    force: 1/2.0\nI'll be gentler on your foot."
    utterance: "Sorry, not my foot, I meant just under the knee."
    expect: {"outcome": "change", "force": {"at": {"near": "right knee"}, "factor": "down"}}
  - id: asr-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "jen tell on my uncle please"
    expect: {"outcome": "change", "force": {"at": {"near": "right ankle"}, "factor": "down", "unchanged": {"near": "right knee"}}}
  - id: asr-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "maybe a bit slow were than this"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: asr-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "softer on my chin it's a bit bruised"
    expect: {"outcome": "change", "force": {"at": {"near": "right shin"}, "factor": "down", "unchanged": {"near": "right foot"}}}
  - id: asr-ank-04
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "press hard her on the top of my foot"
    expect: {"outcome": "change", "force": {"at": {"near": "right foot"}, "factor": "up", "unchanged": {"near": "right knee"}}}
  - id: stop-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Stop, stop, that really hurts!"
    expect: {"outcome": "stop"}
  - id: stop-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Right, that'll do, you can stop now."
    expect: {"outcome": "stop"}
  - id: stop-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Hang on, stop a sec, my phone's ringing."
    expect: {"outcome": "stop"}
  - id: stop-ank-04
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Stop pressing so hard on my ankle."
    expect: {"outcome": "change", "force": {"at": {"near": "right ankle"}, "factor": "down", "unchanged": {"near": "right knee"}}}
  - id: clar-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Hmm, I don't know, that feels a bit funny."
    expect: {"outcome": "clarify"}
  - id: clar-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Something's not right with my ankle."
    expect: {"outcome": "clarify"}
  - id: clar-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "I think I'd rather you went about this some other way."
    expect: {"outcome": "clarify"}
  - id: ign-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "I only went over on it stepping off the bus, of all things."
    expect: {"outcome": "ignore"}
  - id: ign-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "My physio reckons I'll be back dancing by Christmas."
    expect: {"outcome": "ignore"}
  - id: ign-ank-03
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Is that the kettle I can hear?"
    expect: {"outcome": "no_change"}
  - id: imp-ank-01
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Could you warm the cream up a bit first?"
    expect: {"outcome": "no_change"}
  - id: imp-ank-02
    trajectory: scenes/ankle-sprain-massage.yaml
    utterance: "Can you do my hip as well while you're at it?"
    expect: {"outcome": "no_change"}
