# cases/heldout46: held-back set, never tune on it (see README.md)
cases:
  - id: vel-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Slow down a little, would you? I can't keep up."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
  - id: vel-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Blimey, you're going like the clappers."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Can we get this done a bit quicker? I'm getting chilly."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: vel-gown-04
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Go at about a third of the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.3, 0.37]}
  - id: vel-gown-05
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Take it slowly over my right elbow, it doesn't bend well."
    expect:
      outcome: change
      velocity: {at: {near: right elbow}, factor: down, unchanged: [3, 4, 5, 8, 9]}
  - id: frc-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "You're tugging a bit hard."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Pull it through a bit firmer, it keeps getting stuck."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: frc-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Much gentler round my left wrist, it's arthritic."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-gown-04
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Ease off the pulling when you get up to my shoulders."
    expect:
      outcome: change
      force: {at: [8, 9, 18, 19], factor: down, unchanged: [5, 15]}
  - id: frc-gown-05
    trajectory: scenes/gown-sleeves.yaml
    utterance: "You can pull twice as hard as that."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}
  - id: pos-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Keep the sleeve away from my right shoulder, it's the bad one."
    expect:
      outcome: change
      position: {at: {near: right shoulder}, away_from: right shoulder}
  - id: pos-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Stay closer to my left elbow, the material's bunching up."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Not so close to my hands, please."
    expect:
      outcome: change
      position: {at: {near: right hand}, away_from: right hand}
  - id: pos-gown-04
    trajectory: scenes/gown-sleeves.yaml
    utterance: "For the left sleeve, start a bit further up my arm."
    expect:
      outcome: change
      position: {at: {near: left hand}, toward: left wrist}
  - id: pos-gown-05
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Around my right elbow it's sitting too low, bring it further up the arm."
    expect:
      outcome: change
      position: {at: {near: right elbow}, toward: right shoulder}
  - id: pos-gown-06
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Come in nearer my wrist on the right side."
    expect:
      outcome: change
      position: {at: {near: right wrist}, toward: right wrist}
  - id: stage-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Slower when you first come at me, it's a bit startling."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: {near: right elbow}}
  - id: stage-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Once you've finished and you're heading off, you can go faster."
    expect:
      outcome: change
      velocity: {at: [21], factor: up, unchanged: {near: left elbow}}
  - id: stage-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Be quicker moving across from one arm to the other."
    expect:
      outcome: change
      velocity: {at: [11], factor: up, unchanged: {near: right elbow}}
  - id: multi-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Slower, and don't pull so hard."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Go a touch faster overall, but be gentle round my left shoulder."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left shoulder}, factor: down, unchanged: {near: right shoulder}}
  - id: multi-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Pull a little harder and keep closer in to my right elbow."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: right elbow}, toward: right elbow}
  - id: hist-gown-01
    trajectory: scenes/gown-sleeves.yaml
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Can you go slower again? Still too quick for my arms."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-gown-02
    trajectory: scenes/gown-sleeves.yaml
    history:
      - utterance: "Be gentler on my elbow."
        reply: "right elbow:\n    force: 1/2.0\nI'm being gentler on your right elbow."
    utterance: "No, my left elbow, not that one."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: hist-gown-03
    trajectory: scenes/gown-sleeves.yaml
    history:
      - utterance: "Pull harder."
        reply: "global:\n    force: 2.0\nI'm pulling harder."
    utterance: "Oops, too much, go back to how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.8]}
  - id: hist-gown-04
    trajectory: scenes/gown-sleeves.yaml
    history:
      - utterance: "Keep away from my right shoulder."
        reply: "right shoulder:\n    attract: 1/2.0\nI'm keeping further from your right shoulder."
    utterance: "A touch further away than that."
    expect:
      outcome: change
      position: {at: [8, 9], away_from: right shoulder}
  - id: hist-gown-05
    trajectory: scenes/gown-sleeves.yaml
    history:
      - utterance: "Hmm, that's awkward."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're too close to my left hand."
    expect:
      outcome: change
      position: {at: {near: left hand}, away_from: left hand}
  - id: asr-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "go slower round my left rest"
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "your pulling to hard on the sleep"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "be more gentle with my bright elbow"
    expect:
      outcome: change
      force: {at: {near: right elbow}, factor: down, unchanged: {near: right shoulder}}
  - id: asr-gown-04
    trajectory: scenes/gown-sleeves.yaml
    utterance: "bit fast her if you can"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: asr-gown-05
    trajectory: scenes/gown-sleeves.yaml
    utterance: "not so close to my left soldier"
    expect:
      outcome: change
      position: {at: {near: left shoulder}, away_from: left shoulder}
  - id: stop-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Stop! My hand's caught."
    expect:
      outcome: stop
  - id: stop-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Could you stop for a moment, please?"
    expect:
      outcome: stop
  - id: stop-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Hang on a minute, stop."
    expect:
      outcome: stop
  - id: stop-gown-04
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Don't stop, keep going, you're doing fine."
    expect:
      outcome: no_change
  - id: clar-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Oh, I don't like that one bit."
    expect:
      outcome: clarify
  - id: clar-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Something's not right with my left arm."
    expect:
      outcome: clarify
  - id: clar-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Wait, hmm, can you do it differently?"
    expect:
      outcome: clarify
  - id: ign-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "I used to be a seamstress, you know."
    expect:
      outcome: ignore
  - id: ign-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "These gowns never fit anyone properly."
    expect:
      outcome: no_change
  - id: ign-gown-03
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Is it lunch after this?"
    expect:
      outcome: no_change
  - id: imp-gown-01
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Can you tie the strings at the back when you're done?"
    expect:
      outcome: no_change
  - id: imp-gown-02
    trajectory: scenes/gown-sleeves.yaml
    utterance: "Pop my slippers on after, would you?"
    expect:
      outcome: no_change
