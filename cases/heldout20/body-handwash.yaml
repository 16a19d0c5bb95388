# cases/heldout20: held-back set, never tune on it (see README.md)
cases:
  - id: vel-hwash-bus-01
    trajectory: scenes/hand-washing.yaml
    utterance: "Slow down, dear, you're scrubbing like you've a bus to catch."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-hwash-forever-02
    trajectory: scenes/hand-washing.yaml
    utterance: "Goodness, this is taking forever, speed it up."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-hwash-percent-03
    trajectory: scenes/hand-washing.yaml
    utterance: "Try going about 20 percent faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-hwash-knuckles-04
    trajectory: scenes/hand-washing.yaml
    utterance: "Take it slower on my right hand, the knuckles are swollen."
    expect:
      outcome: change
      velocity: {at: {near: right hand}, factor: down, unchanged: {near: left hand}}
  - id: vel-hwash-leftone-05
    trajectory: scenes/hand-washing.yaml
    utterance: "On the left one you could go a tiny bit faster."
    expect:
      outcome: change
      velocity: {at: {near: left hand}, factor: [1.05, 1.6], unchanged: {near: right hand}}
  - id: frc-hwash-tissue-01
    trajectory: scenes/hand-washing.yaml
    utterance: "Gently does it, my skin's like tissue paper these days."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-hwash-paint-02
    trajectory: scenes/hand-washing.yaml
    utterance: "You'll need to scrub a lot harder, I've got fence paint all over them."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-hwash-blood-03
    trajectory: scenes/hand-washing.yaml
    utterance: "Ease off on my right wrist, that's where they took blood this morning."
    expect:
      outcome: change
      force: {at: {near: right wrist}, factor: down, unchanged: {near: left wrist}}
  - id: frc-hwash-carer-04
    trajectory: scenes/hand-washing.yaml
    utterance: "Her left hand can take a bit more pressure than that."
    expect:
      outcome: change
      force: {at: {near: left hand}, factor: [1.05, 1.6], unchanged: {near: right hand}}
  - id: frc-hwash-third-05
    trajectory: scenes/hand-washing.yaml
    utterance: "Only press about a third as hard as you are now."
    expect:
      outcome: change
      force: {at: all, factor: [0.3, 0.4]}
  - id: pos-hwash-ontowrist-01
    trajectory: scenes/hand-washing.yaml
    utterance: "Go a bit further up onto my left wrist, you keep missing it."
    expect:
      outcome: change
      position: {at: {near: left hand}, toward: left wrist}
  - id: pos-hwash-plaster-02
    trajectory: scenes/hand-washing.yaml
    utterance: "Keep away from my right wrist, I've a plaster on it."
    expect:
      outcome: change
      position: {at: {near: right wrist}, away_from: right wrist}
  - id: pos-hwash-ends-03
    trajectory: scenes/hand-washing.yaml
    utterance: "Get in closer to my fingers on the left, you're not reaching the ends of them."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left hand}
  - id: pos-hwash-downarm-04
    trajectory: scenes/hand-washing.yaml
    utterance: "Come further down my right arm onto the back of my hand."
    expect:
      outcome: change
      position: {at: {near: right wrist}, toward: right hand}
  - id: pos-hwash-thumb-05
    trajectory: scenes/hand-washing.yaml
    utterance: "Not so close to my left hand, there's a sore by my thumb."
    expect:
      outcome: change
      position: {at: {near: left hand}, away_from: left hand}
  - id: stage-hwash-beginning-01
    trajectory: scenes/hand-washing.yaml
    utterance: "Come towards me a bit more slowly at the beginning, will you?"
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-hwash-getaway-02
    trajectory: scenes/hand-washing.yaml
    utterance: "When you're all done you can get away faster."
    expect:
      outcome: change
      velocity: {at: [13, 14, 15], factor: up, unchanged: {near: right hand}}
  - id: stage-hwash-across-03
    trajectory: scenes/hand-washing.yaml
    utterance: "Hurry up a bit when you're going across from one hand to the other."
    expect:
      outcome: change
      velocity: {at: [7, 8], factor: [1.05, 1.6], unchanged: {near: right hand}}
  - id: stage-hwash-whip-04
    trajectory: scenes/hand-washing.yaml
    utterance: "Don't whip the flannel away so quickly at the end."
    expect:
      outcome: change
      velocity: {at: [13, 14, 15], factor: down, unchanged: {near: left hand}}
  - id: multi-hwash-slowfirm-01
    trajectory: scenes/hand-washing.yaml
    utterance: "Slower and firmer on my right hand, please."
    expect:
      outcome: change
      velocity: {at: {near: right hand}, factor: down}
      force: {at: {near: right hand}, factor: up}
  - id: multi-hwash-wholething-02
    trajectory: scenes/hand-washing.yaml
    utterance: "Much gentler on the left wrist, and you can speed the whole thing up."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.33, 0.56], unchanged: {near: right wrist}}
      velocity: {at: all, factor: up}
  - id: multi-hwash-allround-03
    trajectory: scenes/hand-washing.yaml
    utterance: "Keep away from my right wrist and go softer all round."
    expect:
      outcome: change
      position: {at: {near: right wrist}, away_from: right wrist}
      force: {at: all, factor: down}
  - id: multi-hwash-onceon-04
    trajectory: scenes/hand-washing.yaml
    utterance: "Slow down on the way over to me, and don't press so hard once you're on."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
      force: {at: all, factor: down}
  - id: hist-hwash-bitmore-01
    trajectory: scenes/hand-washing.yaml
    history:
      - utterance: "Press a little harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Mm, a touch more than that."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: hist-hwash-forget-02
    trajectory: scenes/hand-washing.yaml
    history:
      - utterance: "Speed up a bit."
        reply: "global:\n    velocity: 1.5\nI'm speeding up a bit."
    utterance: "Actually no, forget I said that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.8]}
  - id: hist-hwash-rightone-03
    trajectory: scenes/hand-washing.yaml
    history:
      - utterance: "Gentler on my left hand."
        reply: "left hand:\n    force: 1/2.0\nI'll be gentler on your left hand."
    utterance: "Oh sorry, I meant the right hand, not that one."
    expect:
      outcome: change
      force: {at: {near: right hand}, factor: down}
  - id: hist-hwash-wrists-04
    trajectory: scenes/hand-washing.yaml
    history:
      - utterance: "Ooh, I'm not keen on that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're pressing on my wrists too much."
    expect:
      outcome: change
      force: {at: [3, 5, 9, 11], factor: down}
  - id: hist-hwash-same-05
    trajectory: scenes/hand-washing.yaml
    history:
      - utterance: "Firmer on my left hand."
        reply: "left hand:\n    force: 2.0\nI'm pressing firmer on your left hand."
    utterance: "Do the same on the right one, would you?"
    expect:
      outcome: change
      force: {at: {near: right hand}, factor: up}
  - id: asr-hwash-risk-01
    trajectory: scenes/hand-washing.yaml
    utterance: "go easy on my left risk please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: right wrist}}
  - id: asr-hwash-farmer-02
    trajectory: scenes/hand-washing.yaml
    utterance: "you can scrub a bit farmer than that"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-hwash-andmy-03
    trajectory: scenes/hand-washing.yaml
    utterance: "slow down and my right hand its sore"
    expect:
      outcome: change
      velocity: {at: {near: right hand}, factor: down}
  - id: asr-hwash-rest-04
    trajectory: scenes/hand-washing.yaml
    utterance: "keep off my right rest its got a plaster on"
    expect:
      outcome: change
      position: {at: {near: right wrist}, away_from: right wrist}
  - id: stop-hwash-ring-01
    trajectory: scenes/hand-washing.yaml
    utterance: "Stop, stop, my ring's come off!"
    expect:
      outcome: stop
  - id: stop-hwash-loo-02
    trajectory: scenes/hand-washing.yaml
    utterance: "Stop please, I need the loo."
    expect:
      outcome: stop
  - id: stop-hwash-leftwrist-03
    trajectory: scenes/hand-washing.yaml
    utterance: "Stop rubbing my left wrist so fast."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: {near: right wrist}}
  - id: stop-hwash-timid-04
    trajectory: scenes/hand-washing.yaml
    utterance: "You can stop being so timid, give them a proper scrub."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: clar-hwash-onebit-01
    trajectory: scenes/hand-washing.yaml
    utterance: "Ooh, no, I don't like that one bit."
    expect:
      outcome: clarify
  - id: clar-hwash-peculiar-02
    trajectory: scenes/hand-washing.yaml
    utterance: "My left hand feels ever so peculiar."
    expect:
      outcome: clarify
  - id: clar-hwash-nurse-03
    trajectory: scenes/hand-washing.yaml
    utterance: "That's not how the nurse does it."
    expect:
      outcome: clarify
  - id: ign-hwash-piano-01
    trajectory: scenes/hand-washing.yaml
    utterance: "These hands used to play the organ at chapel every Sunday."
    expect:
      outcome: ignore
  - id: ign-hwash-match-02
    trajectory: scenes/hand-washing.yaml
    utterance: "Did you see the match last night?"
    expect:
      outcome: no_change
  - id: ign-hwash-kettle-03
    trajectory: scenes/hand-washing.yaml
    utterance: "I'll put the kettle on once we're done here, Mum."
    expect:
      outcome: ignore
  - id: imp-hwash-lavender-01
    trajectory: scenes/hand-washing.yaml
    utterance: "Can you use the lavender soap instead?"
    expect:
      outcome: no_change
  - id: imp-hwash-feet-02
    trajectory: scenes/hand-washing.yaml
    utterance: "Do my feet next while you're at it."
    expect:
      outcome: no_change
