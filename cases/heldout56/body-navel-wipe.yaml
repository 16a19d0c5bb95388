# cases/heldout56: held-back set, never tune on it (see README.md)
cases:
  - id: vel-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "That's going a bit fast round my belly button."
    expect:
      outcome: change
      velocity: {at: {near: belly button}, factor: down, unchanged: [10, 19]}
  - id: vel-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "Pick up the pace a bit, would you, I'm getting cold sat here."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "Slow right down, it's very tender today."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-nav-04
    trajectory: scenes/navel-wipe.yaml
    utterance: "Could you do it twice as quick?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 2.05]}
  - id: vel-nav-05
    trajectory: scenes/navel-wipe.yaml
    utterance: "Slower along the crease by my hip, please."
    expect:
      outcome: change
      velocity: {at: {near: right hip}, factor: down, unchanged: [4, 5, 6, 7, 13, 14, 15, 16]}
  - id: frc-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "That's a bit hard on my tummy."
    expect:
      outcome: change
      force: {at: {near: belly button}, factor: down}
  - id: frc-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "You can press a bit firmer along the fold, it's not really getting it clean."
    expect:
      outcome: change
      force: {at: [9, 10, 18, 19], factor: [1.05, 1.6], unchanged: [4, 5, 6, 7, 13, 14, 15, 16]}
  - id: frc-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "Ooh, that's much too rough in my belly button!"
    expect:
      outcome: change
      force: {at: [4, 5, 6, 7, 13, 14, 15, 16], factor: [0.33, 0.6], unchanged: [10, 19]}
  - id: frc-nav-04
    trajectory: scenes/navel-wipe.yaml
    utterance: "Can you push down just slightly more?"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-nav-05
    trajectory: scenes/navel-wipe.yaml
    utterance: "He's wincing a bit, can you try about half the pressure?"
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "Go a bit higher up my tummy, you're too low."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 13, 14, 15, 16], toward: chest}
  - id: pos-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "Lower down a touch, toward the waistband."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 13, 14, 15, 16], toward: right hip}
  - id: pos-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "Watch my right hand, you're coming awfully close to it."
    expect:
      outcome: change
      position: {at: {closest: right hand, count: 2}, away_from: right hand}
  - id: pos-nav-04
    trajectory: scenes/navel-wipe.yaml
    utterance: "You're a bit off to one side, get it more over the middle of my belly button."
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 13, 14, 15, 16], toward: belly button}
  - id: pos-nav-05
    trajectory: scenes/navel-wipe.yaml
    utterance: "Don't go quite so far round toward my hip bone."
    expect:
      outcome: change
      position: {at: {near: right hip}, away_from: right hip}
  - id: pos-nav-06
    trajectory: scenes/navel-wipe.yaml
    utterance: "You gotta go a little further over toward my hip, it's still kinda damp there."
    expect:
      outcome: change
      position: {at: {near: right hip}, toward: right hip}
  - id: stage-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "Drop the approach speed by fifty percent, please."
    expect:
      outcome: change
      velocity: {at: [2], factor: [0.45, 0.55], unchanged: [4, 5, 6, 7]}
  - id: stage-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "Once you're done you can whizz off a bit quicker."
    expect:
      outcome: change
      velocity: {at: [21], factor: up, unchanged: [13, 14, 15, 16, 17, 18, 19]}
  - id: stage-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "Ease off the speed on your way back out."
    expect:
      outcome: change
      velocity: {at: [21], factor: down, unchanged: [13, 14, 15, 16, 17, 18, 19]}
  - id: multi-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "Gentler and a bit slower in the belly button itself."
    expect:
      outcome: change
      force: {at: [4, 5, 6, 7, 13, 14, 15, 16], factor: down, unchanged: [10, 19]}
      velocity: {at: [4, 5, 6, 7], factor: down, unchanged: [10, 19]}
  - id: multi-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "Press harder on the crease but go slower there."
    expect:
      outcome: change
      force: {at: [9, 10, 18, 19], factor: up, unchanged: [4, 5, 6, 7, 13, 14, 15, 16]}
      velocity: {at: [9, 10, 18, 19], factor: down, unchanged: [4, 5, 6, 7, 13, 14, 15, 16]}
  - id: multi-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "Speed up a touch and come up a little higher."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: [4, 5, 6, 7, 13, 14, 15, 16], toward: chest}
  - id: multi-nav-04
    trajectory: scenes/navel-wipe.yaml
    utterance: "Less pressure, and keep well away from the hip."
    expect:
      outcome: change
      force: {at: all, factor: down}
      position: {at: {near: right hip}, away_from: right hip}
  - id: hist-nav-01
    trajectory: scenes/navel-wipe.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Hmm, too much, take it back down a little."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: hist-nav-02
    trajectory: scenes/navel-wipe.yaml
    history:
      - utterance: "Less pressure in my belly button."
        reply: "belly button:\n    force: 1/2.0\nI'll press more gently in your belly button."
    utterance: "Even less."
    expect:
      outcome: change
      force: {at: [4, 5, 6, 7, 13, 14, 15, 16], factor: down, unchanged: [10, 19]}
  - id: hist-nav-03
    trajectory: scenes/navel-wipe.yaml
    history:
      - utterance: "Not so near my hip."
        reply: "right hip:\n    attract: 1/2.0\nI'll stay further from your hip."
    utterance: "Sorry, I got that backwards, I meant closer to it."
    expect:
      outcome: change
      position: {at: {near: right hip}, toward: right hip}
  - id: hist-nav-04
    trajectory: scenes/navel-wipe.yaml
    history:
      - utterance: "This isn't very comfortable."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're pushing too hard on my middle."
    expect:
      outcome: change
      force: {at: [4, 5, 6, 7, 13, 14, 15, 16], factor: down}
  - id: hist-nav-05
    trajectory: scenes/navel-wipe.yaml
    history:
      - utterance: "Slow down when you come towards me."
        reply: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nI'll come towards you more slowly."
    utterance: "Mm, a touch more, please."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [4, 5, 6, 7]}
  - id: asr-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "slow her around my naval please"
    expect:
      outcome: change
      velocity: {at: [4, 5, 6, 7], factor: down}
  - id: asr-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "pressed harder on the crease"
    expect:
      outcome: change
      force: {at: [9, 10, 18, 19], factor: up}
  - id: asr-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "its way to fast for me"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.6]}
  - id: asr-nav-04
    trajectory: scenes/navel-wipe.yaml
    utterance: "can you go a bit hire up my tummy"
    expect:
      outcome: change
      position: {at: [4, 5, 6, 7, 13, 14, 15, 16], toward: chest}
  - id: stop-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "Stop! I think I'm going to be sick."
    expect:
      outcome: stop
  - id: stop-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "Please stop for a moment, my phone's ringing."
    expect:
      outcome: stop
  - id: stop-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "Right, that's enough now, stop."
    expect:
      outcome: stop
  - id: stop-nav-04
    trajectory: scenes/navel-wipe.yaml
    utterance: "Stop pressing so hard in my belly button."
    expect:
      outcome: change
      force: {at: [4, 5, 6, 7, 13, 14, 15, 16], factor: down}
  - id: clar-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "Eee, I'm not keen on that, pet."
    expect:
      outcome: clarify
  - id: clar-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "Something's not right around my hip."
    expect:
      outcome: clarify
  - id: clar-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "Is there another way you could do my tummy?"
    expect:
      outcome: clarify
  - id: ign-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "I had my appendix out when I was nine, you know."
    expect:
      outcome: ignore
  - id: ign-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "These wipes smell nice, is that lavender?"
    expect:
      outcome: ignore
  - id: ign-nav-03
    trajectory: scenes/navel-wipe.yaml
    utterance: "Sorry, I'm ever so ticklish, ha ha."
    expect:
      outcome: no_change
  - id: imp-nav-01
    trajectory: scenes/navel-wipe.yaml
    utterance: "Can you warm the wipe up a bit first?"
    expect:
      outcome: no_change
  - id: imp-nav-02
    trajectory: scenes/navel-wipe.yaml
    utterance: "Do my left knee next while you're down there."
    expect:
      outcome: no_change
