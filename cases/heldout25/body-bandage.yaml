# cases/heldout25: held-back set, never tune on it (see README.md)
# Scene: wrapping a support bandage on the right forearm (scenes/forearm-bandage.yaml, no frame).
cases:
  - id: vel-band-whizzing-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "You're whizzing round, slow down a bit."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: vel-band-twice-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "You could easily go twice as fast as this."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.9, 2.1]}
  - id: vel-band-twenty-03
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Take it about twenty percent slower, please."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [0.75, 0.85]}
  - id: vel-band-wrist-04
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Nice and slow over the wrist, that's the sore bit."
    expect:
      outcome: change
      velocity: {"at": {"near": "right wrist"}, "factor": "down", "unchanged": {"near": "right elbow"}}
  - id: vel-band-elbow-05
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Up by the elbow you can speed up, that bit doesn't hurt."
    expect:
      outcome: change
      velocity: {"at": {"near": "right elbow"}, "factor": "up", "unchanged": {"near": "right wrist"}}
  - id: frc-band-good-bit-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "It needs to be a good bit tighter than that or it'll slip down."
    expect:
      outcome: change
      force: {"at": "all", "factor": "up"}
  - id: frc-band-tingling-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Ease off the pressure a little, my fingers are tingling."
    expect:
      outcome: change
      force: {"at": "all", "factor": [0.6, 0.95]}
  - id: frc-band-hand-03
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Not so tight across the back of my hand."
    expect:
      outcome: change
      force: {"at": {"near": "right hand"}, "factor": "down", "unchanged": {"near": "right elbow"}}
  - id: frc-band-elbow-04
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Firmer round the elbow, please, that's where it always works loose."
    expect:
      outcome: change
      force: {"at": {"near": "right elbow"}, "factor": "up", "unchanged": {"near": "right wrist"}}
  - id: frc-band-circulation-05
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Much, much looser, you're cutting off my circulation!"
    expect:
      outcome: change
      force: {"at": "all", "factor": [0.33, 0.56]}
  - id: pos-band-up-arm-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Start it further up my arm, nearer the elbow."
    expect:
      outcome: change
      position: {"at": {"near": "right wrist"}, "toward": "right elbow"}
  - id: pos-band-wrist-bone-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Keep off my wrist bone if you can, it's very tender."
    expect:
      outcome: change
      position: {"at": {"near": "right wrist"}, "away_from": "right wrist"}
  - id: pos-band-knuckles-03
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Come down a bit more onto my hand, it's not covering my knuckles."
    expect:
      outcome: change
      position: {"at": {"near": "right hand"}, "toward": "right hand"}
  - id: pos-band-crook-04
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Don't go right up into the crook of my elbow, it rubs."
    expect:
      outcome: change
      position: {"at": {"near": "right elbow"}, "away_from": "right elbow"}
  - id: pos-band-closer-wrist-05
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Go a little closer in to my wrist, it's not reaching."
    expect:
      outcome: change
      position: {"at": {"near": "right wrist"}, "toward": "right wrist"}
  - id: stage-band-jumpy-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Come at me a bit more slowly to begin with, it makes me jumpy."
    expect:
      outcome: change
      velocity: {"at": [1, 2], "factor": "down", "unchanged": [3, 4, 5, 6, 7, 10, 11]}
  - id: stage-band-sharpish-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "When you've finished you can move off sharpish."
    expect:
      outcome: change
      velocity: {"at": [13, 14], "factor": "up", "unchanged": [3, 4, 5, 6, 7, 10, 11]}
  - id: stage-band-creep-03
    trajectory: scenes/forearm-bandage.yaml
    utterance: "No need to creep up on me at the start, come in quicker."
    expect:
      outcome: change
      velocity: {"at": [1, 2], "factor": "up", "unchanged": [3, 4, 5, 6, 7, 10, 11]}
  - id: stage-band-pull-away-04
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Go slowly as you pull away at the end, I don't want it catching."
    expect:
      outcome: change
      velocity: {"at": [13, 14], "factor": "down", "unchanged": [3, 4, 5, 6, 7, 10, 11]}
  - id: multi-band-quick-tight-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Quicker, and a wee bit tighter too."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
      force: {"at": "all", "factor": [1.05, 1.6]}
  - id: multi-band-wrist-elbow-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Slow down over my wrist and don't pull so hard at the elbow."
    expect:
      outcome: change
      velocity: {"at": {"near": "right wrist"}, "factor": "down", "unchanged": {"near": "right elbow"}}
      force: {"at": {"near": "right elbow"}, "factor": "down", "unchanged": {"near": "right wrist"}}
  - id: multi-band-bone-gentle-03
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Stay off my wrist bone and go gentler overall."
    expect:
      outcome: change
      force: {"at": "all", "factor": "down"}
      position: {"at": {"near": "right wrist"}, "away_from": "right wrist"}
  - id: multi-band-in-hand-04
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Take it slower coming in, and press harder once you're on my hand."
    expect:
      outcome: change
      velocity: {"at": [1, 2], "factor": "down", "unchanged": [3, 4, 5, 6, 7, 10, 11]}
      force: {"at": {"near": "right hand"}, "factor": "up", "unchanged": {"near": "right elbow"}}
  - id: hist-band-tiny-more-01
    trajectory: scenes/forearm-bandage.yaml
    history:
      - utterance: "Bit tighter please."
        reply: "global:\n    force: 1.3\nI'm making it a little tighter."
    utterance: "A tiny bit more again, then it should hold."
    expect:
      outcome: change
      force: {"at": "all", "factor": [1.05, 1.6]}
  - id: hist-band-forget-02
    trajectory: scenes/forearm-bandage.yaml
    history:
      - utterance: "Go faster round my elbow."
        reply: "right elbow:\n    velocity: 2.0\nI'll go faster round your elbow."
    utterance: "Actually, forget that, put the elbow bit back how it was."
    expect:
      outcome: change
      velocity: {"at": {"near": "right elbow"}, "factor": "down", "unchanged": {"near": "right wrist"}}
  - id: hist-band-meant-elbow-03
    trajectory: scenes/forearm-bandage.yaml
    history:
      - utterance: "Go easy on my wrist."
        reply: "right wrist:\n    force: 1/2.0\nI'll go easy on your wrist."
    utterance: "Oh, sorry, I meant the elbow end, not the wrist end."
    expect:
      outcome: change
      force: {"at": {"near": "right elbow"}, "factor": "down"}
  - id: hist-band-pinching-04
    trajectory: scenes/forearm-bandage.yaml
    history:
      - utterance: "Ooh, that's funny."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's pinching the back of my hand."
    expect:
      outcome: change
      force: {"at": {"near": "right hand"}, "factor": "down", "unchanged": {"near": "right elbow"}}
  - id: hist-band-too-far-05
    trajectory: scenes/forearm-bandage.yaml
    history:
      - utterance: "Keep away from my elbow."
        reply: "right elbow:\n    attract: 1/2.0\nI'll keep away from your elbow."
    utterance: "Not quite so far away, that's overdoing it."
    expect:
      outcome: change
      position: {"at": {"near": "right elbow"}, "toward": "right elbow"}
  - id: asr-band-risk-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "go gentle on my risk its sore"
    expect:
      outcome: change
      force: {"at": {"near": "right wrist"}, "factor": "down", "unchanged": {"near": "right elbow"}}
  - id: asr-band-farmer-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "a bit farmer round the elbow"
    expect:
      outcome: change
      force: {"at": {"near": "right elbow"}, "factor": "up", "unchanged": {"near": "right wrist"}}
  - id: asr-band-your-going-03
    trajectory: scenes/forearm-bandage.yaml
    utterance: "slow down your going to quick with the bandage"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
  - id: asr-band-el-bow-04
    trajectory: scenes/forearm-bandage.yaml
    utterance: "stay away from my el bow"
    expect:
      outcome: change
      position: {"at": {"near": "right elbow"}, "away_from": "right elbow"}
  - id: asr-band-quick-or-05
    trajectory: scenes/forearm-bandage.yaml
    utterance: "you can go quick or now im used to it"
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
  - id: stop-band-pinching-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Stop, it's pinching the skin on my arm!"
    expect:
      outcome: stop
  - id: stop-band-nurse-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Please stop now, the nurse wants to have a look first."
    expect:
      outcome: stop
  - id: stop-band-squeezing-03
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Can you stop squeezing my wrist so much?"
    expect:
      outcome: change
      force: {"at": {"near": "right wrist"}, "factor": "down", "unchanged": {"near": "right elbow"}}
  - id: stop-band-dawdling-04
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Stop dawdling, it's only a bandage."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
  - id: clar-band-funny-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Hang on, that feels a bit funny under the bandage."
    expect:
      outcome: clarify
  - id: clar-band-elbow-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "My elbow's not happy with that."
    expect:
      outcome: clarify
  - id: clar-band-face-03
    trajectory: scenes/forearm-bandage.yaml
    utterance: "She's pulling a face, I don't think she likes that."
    expect:
      outcome: clarify
  - id: ign-band-kerb-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "I did this tripping on the kerb outside the post office."
    expect:
      outcome: ignore
  - id: ign-band-mum-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Nearly done now, Mum, you're doing brilliantly."
    expect:
      outcome: ignore
  - id: imp-band-ankle-01
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Can you do my left ankle while you're at it?"
    expect:
      outcome: no_change
  - id: imp-band-itchy-02
    trajectory: scenes/forearm-bandage.yaml
    utterance: "Make the bandage less itchy, would you?"
    expect:
      outcome: no_change
