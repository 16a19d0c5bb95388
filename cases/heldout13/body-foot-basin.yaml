# cases/heldout13: held-back set, never tune on it (see README.md)
cases:
  - id: vel-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "You can crack on a fair bit quicker than this."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
  - id: vel-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "Slower on my left foot, please."
    expect:
      outcome: change
      velocity: {"at": [11, 12, 13, 15, 16, 17], "factor": "down", "unchanged": [3, 4, 5, 7, 8, 9]}
  - id: vel-foot-03
    trajectory: scenes/foot-basin.yaml
    utterance: "Could you do my right foot at about half the speed?"
    expect:
      outcome: change
      velocity: {"at": [3, 4, 5, 7, 8, 9], "factor": "down", "unchanged": [11, 12, 13, 15, 16, 17]}
  - id: vel-foot-04
    trajectory: scenes/foot-basin.yaml
    utterance: "Speed up a little when you do the left one."
    expect:
      outcome: change
      velocity: {"at": [11, 12, 13, 15, 16, 17], "factor": "up", "unchanged": [3, 4, 5, 7, 8, 9]}
  - id: frc-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "Gently on my ankles, they're swollen."
    expect:
      outcome: change
      force: {"at": [5, 9, 13, 17], "factor": "down"}
  - id: frc-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "Not so heavy on the right foot."
    expect:
      outcome: change
      force: {"at": [3, 4, 5, 7, 8, 9], "factor": "down", "unchanged": [11, 12, 13, 15, 16, 17]}
  - id: frc-foot-03
    trajectory: scenes/foot-basin.yaml
    utterance: "Put a lot more elbow grease into it, they're filthy."
    expect:
      outcome: change
      force: {"at": "all", "factor": [1.8, 3.0]}
  - id: frc-foot-04
    trajectory: scenes/foot-basin.yaml
    utterance: "Can you use about 25 percent less pressure?"
    expect:
      outcome: change
      force: {"at": "all", "factor": [0.72, 0.78]}
  - id: pos-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "Shift over a little to my left."
    expect:
      outcome: change
      position: {"at": "all", "direction": "left"}
  - id: pos-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "A touch further forward, please."
    expect:
      outcome: change
      position: {"at": "all", "direction": "forward"}
  - id: pos-foot-03
    trajectory: scenes/foot-basin.yaml
    utterance: "Keep away from the edge of the basin, you nearly clipped it."
    expect:
      outcome: change
      position: {"at": {"near": "basin rim"}, "away_from": "basin rim"}
  - id: pos-foot-04
    trajectory: scenes/foot-basin.yaml
    utterance: "Don't go so close to my right ankle, it's got a sore."
    expect:
      outcome: change
      position: {"at": {"near": "right ankle"}, "away_from": "right ankle"}
  - id: pos-foot-05
    trajectory: scenes/foot-basin.yaml
    utterance: "Go a bit higher up my right leg."
    expect:
      outcome: change
      position: {"at": {"near": "right ankle"}, "toward": "right knee"}
  - id: stage-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "Come in a bit slower at the start, before you touch my feet."
    expect:
      outcome: change
      velocity: {"at": [1, 2], "factor": "down", "unchanged": [3, 4, 5, 7, 8, 9, 11, 12, 13, 15, 16, 17]}
  - id: stage-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "When you've finished and you're pulling back out, you can go faster."
    expect:
      outcome: change
      velocity: {"at": [18, 19], "factor": "up", "unchanged": [3, 4, 5, 7, 8, 9, 11, 12, 13, 15, 16, 17]}
  - id: stage-foot-03
    trajectory: scenes/foot-basin.yaml
    utterance: "Go quicker when you're crossing over from one foot to the other."
    expect:
      outcome: change
      velocity: {"at": [10], "factor": "up", "unchanged": [3, 4, 5, 7, 8, 9, 11, 12, 13, 15, 16, 17]}
  - id: multi-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "Slower and firmer, like you're really scrubbing."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
      force: {"at": "all", "factor": "up"}
  - id: multi-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "Lighter on the left foot and a bit quicker everywhere."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.05, 1.6]}
      force: {"at": [11, 12, 13, 15, 16, 17], "factor": "down", "unchanged": [3, 4, 5, 7, 8, 9]}
  - id: multi-foot-03
    trajectory: scenes/foot-basin.yaml
    utterance: "Move a little to my right and press a bit harder."
    expect:
      outcome: change
      position: {"at": "all", "direction": "right"}
      force: {"at": "all", "factor": [1.05, 1.6]}
  - id: multi-foot-04
    trajectory: scenes/foot-basin.yaml
    utterance: "Keep clear of my left ankle and go slower on that foot."
    expect:
      outcome: change
      position: {"at": {"near": "left ankle"}, "away_from": "left ankle"}
      velocity: {"at": [11, 12, 13, 15, 16, 17], "factor": "down", "unchanged": [3, 4, 5, 7, 8, 9]}
  - id: hist-foot-01
    trajectory: scenes/foot-basin.yaml
    history:
      - utterance: "Press harder on my right foot."
        reply: "right foot:\n    force: 2.0\nI'm pressing harder on your right foot."
    utterance: "Now do the same on the left."
    expect:
      outcome: change
      force: {"at": [11, 12, 13, 15, 16, 17], "factor": "up", "unchanged": [3, 4, 5, 7, 8, 9]}
  - id: hist-foot-02
    trajectory: scenes/foot-basin.yaml
    history:
      - utterance: "Move a bit to the left."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
    utterance: "Oops, other way, sorry."
    expect:
      outcome: change
      position: {"at": "all", "direction": "right"}
  - id: hist-foot-03
    trajectory: scenes/foot-basin.yaml
    history:
      - utterance: "Slow down on my ankles."
        reply: "right ankle:\n    velocity: 1/2.0\nleft ankle:\n    velocity: 1/2.0\nI'm slowing down at your ankles."
    utterance: "Forget that, go back to normal."
    expect:
      outcome: change
      velocity: {"at": [5, 9, 13, 17], "factor": "up"}
  - id: hist-foot-04
    trajectory: scenes/foot-basin.yaml
    history:
      - utterance: "Hmm, no."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're pressing too hard on my toes."
    expect:
      outcome: change
      force: {"at": [3, 7, 11, 15], "factor": "down"}
  - id: hist-foot-05
    trajectory: scenes/foot-basin.yaml
    history:
      - utterance: "Stay further from my left ankle."
        reply: "left ankle:\n    attract: 1/2.0\nI'm keeping further from your left ankle."
    utterance: "Not that far, come back a bit."
    expect:
      outcome: change
      position: {"at": {"near": "left ankle"}, "toward": "left ankle"}
  - id: asr-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "be a bit more gentle on my left uncle"
    expect:
      outcome: change
      force: {"at": {"near": "left ankle"}, "factor": "down", "unchanged": [3, 4, 5, 7, 8, 9]}
  - id: asr-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "slow her on the right foot"
    expect:
      outcome: change
      velocity: {"at": [3, 4, 5, 7, 8, 9], "factor": "down", "unchanged": [11, 12, 13, 15, 16, 17]}
  - id: asr-foot-03
    trajectory: scenes/foot-basin.yaml
    utterance: "press hard are on my toes"
    expect:
      outcome: change
      force: {"at": [3, 7, 11, 15], "factor": "up"}
  - id: asr-foot-04
    trajectory: scenes/foot-basin.yaml
    utterance: "mind the basin room"
    expect:
      outcome: change
      position: {"at": {"near": "basin rim"}, "away_from": "basin rim"}
  - id: stop-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "Stop, the water's gone cold."
    expect:
      outcome: stop
  - id: stop-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "Can you stop a minute? I need to scratch my nose."
    expect:
      outcome: stop
  - id: stop-foot-03
    trajectory: scenes/foot-basin.yaml
    utterance: "Oh! Stop, stop!"
    expect:
      outcome: stop
  - id: stop-foot-04
    trajectory: scenes/foot-basin.yaml
    utterance: "Stop rubbing so hard on my toes."
    expect:
      outcome: change
      force: {"at": [3, 7, 11, 15], "factor": "down"}
  - id: stop-foot-05
    trajectory: scenes/foot-basin.yaml
    utterance: "Stop going near the rim of the basin."
    expect:
      outcome: change
      position: {"at": {"near": "basin rim"}, "away_from": "basin rim"}
  - id: clar-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "That feels a bit peculiar, that does."
    expect:
      outcome: clarify
  - id: clar-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "Ooh, my left ankle doesn't like that."
    expect:
      outcome: clarify
  - id: clar-foot-03
    trajectory: scenes/foot-basin.yaml
    utterance: "Hmm, not quite, try again."
    expect:
      outcome: clarify
  - id: ign-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "My daughter bought me these slippers for Christmas."
    expect:
      outcome: ignore
  - id: imp-foot-01
    trajectory: scenes/foot-basin.yaml
    utterance: "Could you top the basin up with some hot water?"
    expect:
      outcome: no_change
  - id: imp-foot-02
    trajectory: scenes/foot-basin.yaml
    utterance: "Give my shoulders a wash as well while you're there."
    expect:
      outcome: no_change
