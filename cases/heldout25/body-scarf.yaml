# cases/heldout25: held-back set, never tune on it (see README.md)
# Scene: wrapping a wool scarf round a seated person's neck (scenes/scarf-wrap.yaml, has a frame).
cases:
  - id: vel-scarf-steady-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Ooh, steady on, that's all a bit quick for me."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: vel-scarf-quicker-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "You can go a fair bit quicker than that, I'm not made of glass."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
  - id: vel-scarf-half-03
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Could you take it at half the speed you're doing now?"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [0.45, 0.55]}
  - id: vel-scarf-carer-neck-04
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Go extra slowly when you're going round the back of his neck, he's got a stiff neck."
    expect:
      outcome: change
      velocity: {"at": {"near": "back of the neck"}, "factor": "down", "unchanged": {"near": "left shoulder"}}
  - id: vel-scarf-touch-05
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Just a touch faster, my love, you're doing fine."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.05, 1.6]}
  - id: frc-scarf-looser-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "It's a bit on the tight side, can you keep it looser?"
    expect:
      outcome: change
      force: {"at": "all", "factor": "down"}
  - id: frc-scarf-snugger-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Pull it a little snugger, I don't want a draught getting in."
    expect:
      outcome: change
      force: {"at": "all", "factor": [1.05, 1.6]}
  - id: frc-scarf-chin-03
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Be ever so gentle under my chin, I've just had a tooth out."
    expect:
      outcome: change
      force: {"at": {"near": "chin"}, "factor": "down", "unchanged": {"near": "left shoulder"}}
  - id: frc-scarf-rshoulder-04
    trajectory: scenes/scarf-wrap.yaml
    utterance: "You can press it down a lot firmer on my right shoulder, it keeps sliding off."
    expect:
      outcome: change
      force: {"at": {"near": "right shoulder"}, "factor": [1.8, 3.0], "unchanged": {"near": "left shoulder"}}
  - id: frc-scarf-swallow-05
    trajectory: scenes/scarf-wrap.yaml
    utterance: "That's way too tight, I can hardly swallow."
    expect:
      outcome: change
      force: {"at": "all", "factor": [0.33, 0.56]}
  - id: pos-scarf-left-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Could you shift it a smidge over to my left?"
    expect:
      outcome: change
      position: {"at": "all", "direction": "left"}
  - id: pos-scarf-lower-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Have it sitting a bit lower down, it's right up round my ears."
    expect:
      outcome: change
      position: {"at": "all", "direction": "down"}
  - id: pos-scarf-neck-close-03
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Keep it in closer to the back of my neck, there's a gap letting the cold in."
    expect:
      outcome: change
      position: {"at": {"near": "back of the neck"}, "toward": "back of the neck"}
  - id: pos-scarf-chin-away-04
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Not so close to my chin, the wool's tickling me."
    expect:
      outcome: change
      position: {"at": {"near": "chin"}, "away_from": "chin"}
  - id: pos-scarf-jab-05
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Keep away from my left shoulder, I had my flu jab there this morning."
    expect:
      outcome: change
      position: {"at": {"near": "left shoulder"}, "away_from": "left shoulder"}
  - id: stage-scarf-start-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Come in slowly at the start so I can see you coming."
    expect:
      outcome: change
      velocity: {"at": [1, 2], "factor": "down", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-scarf-tucked-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Once you've tucked the end in you can zip off quicker."
    expect:
      outcome: change
      velocity: {"at": [11, 12], "factor": "up", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-scarf-toward-03
    trajectory: scenes/scarf-wrap.yaml
    utterance: "When you're coming towards me could you take it a bit easier?"
    expect:
      outcome: change
      velocity: {"at": [1, 2], "factor": "down", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-scarf-hang-04
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Don't hang about on the way back out, I want to see the telly."
    expect:
      outcome: change
      velocity: {"at": [11, 12], "factor": "up", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: multi-scarf-slow-loose-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Slower please, and not so tight either."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
      force: {"at": "all", "factor": "down"}
  - id: multi-scarf-neck-snug-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Slow down going round the back of my neck, and you can pull it a bit snugger all over."
    expect:
      outcome: change
      velocity: {"at": {"near": "back of the neck"}, "factor": "down", "unchanged": {"near": "right shoulder"}}
      force: {"at": "all", "factor": [1.05, 1.6]}
  - id: multi-scarf-forward-slow-03
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Bring it forward a touch and go a little slower while you're at it."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [0.6, 0.95]}
      position: {"at": "all", "direction": "forward"}
  - id: multi-scarf-lshoulder-leave-04
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Gentler on my left shoulder, and quicker when you're coming away at the end."
    expect:
      outcome: change
      velocity: {"at": [11, 12], "factor": "up", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10]}
      force: {"at": {"near": "left shoulder"}, "factor": "down", "unchanged": {"near": "right shoulder"}}
  - id: hist-scarf-even-slower-01
    trajectory: scenes/scarf-wrap.yaml
    history:
      - utterance: "Could you go a bit slower?"
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Even slower than that, if you don't mind."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: hist-scarf-undo-02
    trajectory: scenes/scarf-wrap.yaml
    history:
      - utterance: "Pull it tighter."
        reply: "global:\n    force: 2.0\nI'm pulling it tighter."
    utterance: "No, no, put it back how it was before."
    expect:
      outcome: change
      force: {"at": "all", "factor": [0.45, 0.55]}
  - id: hist-scarf-other-way-03
    trajectory: scenes/scarf-wrap.yaml
    history:
      - utterance: "Move it over to my left a bit."
        reply: "global:\n    shift:\n        left: 0.03\nI'll move it a bit to your left."
    utterance: "Sorry, I meant the other way, over to my right."
    expect:
      outcome: change
      position: {"at": "all", "direction": "right"}
  - id: hist-scarf-meant-chin-04
    trajectory: scenes/scarf-wrap.yaml
    history:
      - utterance: "Be gentler at the back of my neck."
        reply: "back of the neck:\n    force: 1/2.0\nI'll be gentler at the back of your neck."
    utterance: "No, I meant under my chin, not round the back."
    expect:
      outcome: change
      force: {"at": {"near": "chin"}, "factor": "down"}
  - id: hist-scarf-answer-05
    trajectory: scenes/scarf-wrap.yaml
    history:
      - utterance: "Ooh, I'm not sure about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's just going round me too fast, that's all."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: asr-scarf-to-fast-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "slow down a bit its going round to fast"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: asr-scarf-loser-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "can you make it loser around my neck"
    expect:
      outcome: change
      force: {"at": {"near": "back of the neck"}, "factor": "down"}
  - id: asr-scarf-chain-03
    trajectory: scenes/scarf-wrap.yaml
    utterance: "not so tight under my chain please"
    expect:
      outcome: change
      force: {"at": {"near": "chin"}, "factor": "down", "unchanged": {"near": "left shoulder"}}
  - id: asr-scarf-lift-04
    trajectory: scenes/scarf-wrap.yaml
    utterance: "your pressing to hard on my lift shoulder"
    expect:
      outcome: change
      force: {"at": {"near": "left shoulder"}, "factor": "down", "unchanged": {"near": "right shoulder"}}
  - id: asr-scarf-quick-her-05
    trajectory: scenes/scarf-wrap.yaml
    utterance: "you can go a bit quick her now"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
  - id: stop-scarf-earring-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Stop! Stop, it's caught on my earring."
    expect:
      outcome: stop
  - id: stop-scarf-cough-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Please stop, I've got a tickly cough coming on."
    expect:
      outcome: stop
  - id: stop-scarf-pulling-03
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Stop pulling it so tight, pet."
    expect:
      outcome: change
      force: {"at": "all", "factor": "down"}
  - id: stop-scarf-dont-04
    trajectory: scenes/scarf-wrap.yaml
    utterance: "No, don't stop, that's lovely and cosy."
    expect:
      outcome: no_change
  - id: clar-scarf-not-how-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Hmm, no, that's not how my daughter usually does my scarf."
    expect:
      outcome: clarify
  - id: clar-scarf-neck-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Something's not right at the back of my neck."
    expect:
      outcome: clarify
  - id: clar-scarf-dunno-03
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Ooh, I don't know about the way you're doing that, dear."
    expect:
      outcome: clarify
  - id: ign-scarf-knitted-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "My granddaughter knitted this one for me last Christmas."
    expect:
      outcome: ignore
  - id: ign-scarf-rain-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Is it still drizzling out there, do you know?"
    expect:
      outcome: no_change
  - id: imp-scarf-hat-01
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Pop my woolly hat on for me as well, would you?"
    expect:
      outcome: no_change
  - id: imp-scarf-warmer-02
    trajectory: scenes/scarf-wrap.yaml
    utterance: "Can you make the scarf itself a bit warmer?"
    expect:
      outcome: no_change
