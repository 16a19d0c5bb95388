# cases/heldout61: held-back set, never tune on it (see README.md)
cases:
  - id: vel-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "Could you slow it down some? It's a little quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Honestly, you can get a wriggle on, my feet aren't made of glass."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "Crikey, that's far too fast, slow right down."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-cal-04
    trajectory: scenes/callus-pumice.yaml
    utterance: "Take your time round the big toe, will you?"
    expect:
      outcome: change
      velocity: {at: {near: left big toe}, factor: down, unchanged: {near: left heel}}
  - id: vel-cal-05
    trajectory: scenes/callus-pumice.yaml
    utterance: "The heel's as tough as old boots, you can whizz over that bit quicker."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: up, unchanged: {near: left big toe}}
  - id: vel-cal-06
    trajectory: scenes/callus-pumice.yaml
    utterance: "Speed it up by about twenty percent, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: frc-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "You can press a bit harder, that hard skin won't budge otherwise."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Ow, you're being too rough with me, love."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "Ease off on the toe, it's sore there."
    expect:
      outcome: change
      force: {at: {near: left big toe}, factor: down, unchanged: {near: left heel}}
  - id: frc-cal-04
    trajectory: scenes/callus-pumice.yaml
    utterance: "Give the heel a proper good scrub, much firmer than that."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: [1.8, 3.0], unchanged: {near: left big toe}}
  - id: frc-cal-05
    trajectory: scenes/callus-pumice.yaml
    utterance: "Can you go about half as hard?"
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "You're rubbing too far from the heel, get right onto it."
    expect:
      outcome: change
      position: {at: {near: left heel}, toward: left heel}
  - id: pos-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Mind my ankle bone, keep well clear of it."
    expect:
      outcome: change
      position: {at: {closest: left ankle, count: 2}, away_from: left ankle}
  - id: pos-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "Go a touch further up, towards the ankle."
    expect:
      outcome: change
      position: {at: {near: left heel}, toward: left ankle}
  - id: pos-cal-04
    trajectory: scenes/callus-pumice.yaml
    utterance: "Don't get so close to the tip of my big toe."
    expect:
      outcome: change
      position: {at: {near: left big toe}, away_from: left big toe}
  - id: pos-cal-05
    trajectory: scenes/callus-pumice.yaml
    utterance: "You're too far back on the heel, come a bit down the foot towards my toes."
    expect:
      outcome: change
      position: {at: {near: left heel}, toward: left big toe}
  - id: stage-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "Don't rush at me at the start, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Once you're done with my foot, feel free to pull away faster."
    expect:
      outcome: change
      velocity: {at: [13], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "When you're heading off afterwards, ease up on the speed a bit."
    expect:
      outcome: change
      velocity: {at: [13], factor: [0.6, 0.95], unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: multi-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "Slower with that pumice, and don't be so heavy-handed with it either."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Quicker on the heel but softer on the big toe."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: up, unchanged: {near: left big toe}}
      force: {at: {near: left big toe}, factor: down, unchanged: {near: left heel}}
  - id: multi-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "Press harder and move closer onto the heel."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: up}
      position: {at: {near: left heel}, toward: left heel}
  - id: hist-cal-01
    trajectory: scenes/callus-pumice.yaml
    history:
      - utterance: "Go a bit gentler."
        reply: "global:\n    force: 1/1.5\nI'm pressing a bit more gently."
    utterance: "Even gentler than that, please."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-cal-02
    trajectory: scenes/callus-pumice.yaml
    history:
      - utterance: "Faster, please."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Mm, no, I liked the old speed better, put it back."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: hist-cal-03
    trajectory: scenes/callus-pumice.yaml
    history:
      - utterance: "Softer on my heel."
        reply: "left heel:\n    force: 1/2.0\nI'm going softer on your heel."
    utterance: "Sorry, I meant my toe, not the heel."
    expect:
      outcome: change
      force: {at: {near: left big toe}, factor: down}
  - id: hist-cal-04
    trajectory: scenes/callus-pumice.yaml
    history:
      - utterance: "That feels a bit strange."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's just too much pressure."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-cal-05
    trajectory: scenes/callus-pumice.yaml
    history:
      - utterance: "Slow down near my big toe."
        reply: "left big toe:\n    velocity: 1/2.0\nI'm slowing down near your big toe."
    utterance: "A touch more on that."
    expect:
      outcome: change
      velocity: {at: {near: left big toe}, factor: [0.6, 0.95], unchanged: {near: left heel}}
  - id: asr-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "press harder on the heal"
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: up, unchanged: {near: left big toe}}
  - id: asr-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "whoa slow down your going way to fast on my foot"
    expect:
      outcome: change
      velocity: {at: [3, 4, 5, 6, 9, 10, 11, 12], factor: [0.33, 0.56]}
  - id: asr-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "be more jen tall round the big tow"
    expect:
      outcome: change
      force: {at: {near: left big toe}, factor: down, unchanged: {near: left heel}}
  - id: asr-cal-04
    trajectory: scenes/callus-pumice.yaml
    utterance: "keep away from my uncle it's tender"
    expect:
      outcome: change
      position: {at: {closest: left ankle, count: 2}, away_from: left ankle}
  - id: asr-cal-05
    trajectory: scenes/callus-pumice.yaml
    utterance: "use a bit less fours on it"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: stop-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "Stop! Ouch, that's catching the cracked bit."
    expect:
      outcome: stop
  - id: stop-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Can you stop for a second, I need to sneeze."
    expect:
      outcome: stop
  - id: stop-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "Right, stop now please, my heel's had plenty."
    expect:
      outcome: stop
  - id: stop-cal-04
    trajectory: scenes/callus-pumice.yaml
    utterance: "Stop scrubbing so hard on my heel."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: left big toe}}
  - id: clar-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "Hmm, no, that's not how the chiropodist does it."
    expect:
      outcome: clarify
  - id: clar-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Something feels off with my big toe."
    expect:
      outcome: clarify
  - id: clar-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "Um, that's a funny feeling on the heel."
    expect:
      outcome: clarify
  - id: ign-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "My feet have been rubbish ever since the army."
    expect:
      outcome: ignore
  - id: ign-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Is it still raining out there, Jean?"
    expect:
      outcome: ignore
  - id: ign-cal-03
    trajectory: scenes/callus-pumice.yaml
    utterance: "These new slippers are murder on my feet."
    expect:
      outcome: ignore
  - id: imp-cal-01
    trajectory: scenes/callus-pumice.yaml
    utterance: "Can you do my elbows while you're at it? They're rough too."
    expect:
      outcome: no_change
  - id: imp-cal-02
    trajectory: scenes/callus-pumice.yaml
    utterance: "Make the foot soak a bit warmer, would you?"
    expect:
      outcome: no_change
