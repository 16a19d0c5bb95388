# cases/heldout51: held-back set, never tune on it (see README.md)

cases:
  - id: vel-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "You can get a move on, pet."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Slightly slower on the whole, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "That's much too fast for my liking."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-heel-04
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Could you go about twenty percent quicker with the pads?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-heel-05
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Slow it down when you get round to my left ankle."
    expect:
      outcome: change
      velocity: {at: {near: left ankle}, factor: down, unchanged: {near: right heel}}
  - id: frc-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Push it on firmer so it actually sticks."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Ow, that's too hard!"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Be gentler on my right heel, there's a blister coming."
    expect:
      outcome: change
      force: {at: {near: right heel}, factor: down, unchanged: {near: left heel}}
  - id: frc-heel-04
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Double the pressure on the left heel so the pad stays put."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: up, unchanged: {near: right heel}}
  - id: frc-heel-05
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Just a little less pressure all round."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: pos-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "You're not quite on my right heel, get in closer."
    expect:
      outcome: change
      position: {at: {near: right heel}, toward: right heel}
  - id: pos-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Don't go so near my left ankle, that's where the sore is."
    expect:
      outcome: change
      position: {at: {near: left ankle}, away_from: left ankle}
  - id: pos-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "On the right foot, smooth it a bit further up my leg."
    expect:
      outcome: change
      position: {at: {near: right heel}, toward: right ankle}
  - id: pos-heel-04
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "On the left one you're creeping up, come lower down nearer the heel."
    expect:
      outcome: change
      position: {at: {near: left ankle}, toward: left heel}
  - id: pos-heel-05
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Carry on up past the ankle on my right leg."
    expect:
      outcome: change
      position: {at: {near: right ankle}, toward: right knee}
  - id: pos-heel-06
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Not so close to my right heel, it's awfully tender."
    expect:
      outcome: change
      position: {at: {near: right heel}, away_from: right heel}
  - id: stage-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Come in slower at the beginning, I get jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "When you pull away at the end, a bit quicker."
    expect:
      outcome: change
      velocity: {at: [14, 15], factor: [1.05, 1.6], unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Going over from one foot to the other, you can speed up."
    expect:
      outcome: change
      velocity: {at: [7, 8], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: multi-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Press harder on the right heel but go slower."
    expect:
      outcome: change
      velocity: {at: {near: right heel}, factor: down}
      force: {at: {near: right heel}, factor: up, unchanged: {near: left heel}}
  - id: multi-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Lighter, and a touch slower, the whole way through."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: down}
  - id: multi-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Faster on the left foot, and a little less pressure there."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: up, unchanged: {near: right heel}}
      force: {at: {near: left heel}, factor: down, unchanged: {near: right heel}}
  - id: hist-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a bit."
    utterance: "And a little more."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    history:
      - utterance: "Press firmer on my left heel."
        reply: "left heel:\n    force: 2.0\nI'm pressing firmer on your left heel."
    utterance: "Hmm, scrap that."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: right heel}}
  - id: hist-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    history:
      - utterance: "That feels odd on my right foot."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your right foot?"
    utterance: "It's going too quick there."
    expect:
      outcome: change
      velocity: {at: {near: right heel}, factor: down, unchanged: {near: left heel}}
  - id: hist-heel-04
    trajectory: scenes/heel-pad-dressing.yaml
    history:
      - utterance: "Stay closer to my right ankle."
        reply: "right ankle:\n    attract: 2.0\nI'm staying closer to your right ankle."
    utterance: "Even closer in than that, please."
    expect:
      outcome: change
      position: {at: {near: right ankle}, toward: right ankle}
  - id: hist-heel-05
    trajectory: scenes/heel-pad-dressing.yaml
    history:
      - utterance: "Less pressure on the right heel."
        reply: "right heel:\n    force: 1/2.0\nI'm using less pressure on your right heel."
    utterance: "Sorry, I meant the left one."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down}
  - id: asr-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "slow down on the right heal"
    expect:
      outcome: change
      velocity: {at: {near: right heel}, factor: down, unchanged: {near: left heel}}
  - id: asr-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "softer on the left he'll please"
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: right heel}}
  - id: asr-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "could you pushed a bit harder"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-heel-04
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "keep away from my left uncle please it's sore"
    expect:
      outcome: change
      position: {at: {near: left ankle}, away_from: left ankle}
  - id: asr-heel-05
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "go fast her on the way out"
    expect:
      outcome: change
      velocity: {at: [14, 15], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stop-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Stop! That's the sore one."
    expect:
      outcome: stop
  - id: stop-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Please stop, I want to shift my legs a bit."
    expect:
      outcome: stop
  - id: stop-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Hang on, stop a sec."
    expect:
      outcome: stop
  - id: stop-heel-04
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Can you stop going so near my right ankle?"
    expect:
      outcome: change
      position: {at: {near: right ankle}, away_from: right ankle}
  - id: clar-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Erm, that feels a bit funny."
    expect:
      outcome: clarify
  - id: clar-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "That's not right on my left foot."
    expect:
      outcome: clarify
  - id: clar-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Oh no, no, not like that."
    expect:
      outcome: clarify
  - id: ign-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "These footstools are ever so comfy."
    expect:
      outcome: ignore
  - id: ign-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "My daughter's popping in on Sunday with the little one."
    expect:
      outcome: ignore
  - id: ign-heel-03
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "I used to go ballroom dancing at the Palais every Saturday."
    expect:
      outcome: ignore
  - id: imp-heel-01
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Put one of those pads on my hip too while you're at it."
    expect:
      outcome: no_change
  - id: imp-heel-02
    trajectory: scenes/heel-pad-dressing.yaml
    utterance: "Can you make the pad a bit cooler?"
    expect:
      outcome: no_change
