# cases/heldout63: held-back set, never tune on it (see README.md)
# part B: roll-on-deodorant (assistive, body); trajectory: scenes/roll-on-deodorant.yaml
cases:
  - id: vel-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Whoa, you're going like the clappers."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Could you speed it up a little? The minibus comes at ten."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Go about twenty percent quicker with the roll-on, would you."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-deo-04
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Take your time under my right arm, it's sore from the drip."
    expect:
      outcome: change
      velocity: {at: {near: right armpit}, factor: down, unchanged: {near: left armpit}}
  - id: vel-deo-05
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "That's painfully slow, dear, you can go loads faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: frc-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Not so firm, it's only deodorant."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Press it on properly, it's not going on."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Really gently on the left side, I've had lymph nodes out there."
    expect:
      outcome: change
      force: {at: {near: left armpit}, factor: [0.25, 0.7], unchanged: {near: right armpit}}
  - id: frc-deo-04
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "You can be a little firmer on the right."
    expect:
      outcome: change
      force: {at: {near: right armpit}, factor: [1.02, 1.7], unchanged: {near: left armpit}}
  - id: frc-deo-05
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Cut the pressure by half, would you?"
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Can you shift it a touch to my left?"
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: pos-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Go a little higher, you're too low down."
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: pos-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "You're too far forward, it's going on my front, move it back a bit."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: pos-deo-04
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "You're right up in the middle of my left armpit, keep a bit further out from it."
    expect:
      outcome: change
      position: {at: {near: left armpit}, away_from: left armpit}
  - id: pos-deo-05
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "On the right side you're barely reaching the middle, get closer in."
    expect:
      outcome: change
      position: {at: {near: right armpit}, toward: right armpit}
  - id: pos-deo-06
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Lower down a fraction, it's tickling up there."
    expect:
      outcome: change
      position: {at: all, direction: down}
  - id: stage-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Come at me a bit slower to begin with, you made me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.6, 0.95], unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "When you pull away at the end, you can hurry up."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Don't rush off afterwards, slow down as you leave."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: multi-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Lighter and quicker, please, just a quick swipe."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: multi-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Slower on the left side, and press less on the right."
    expect:
      outcome: change
      velocity: {at: {near: left armpit}, factor: down, unchanged: {near: right armpit}}
      force: {at: {near: right armpit}, factor: down, unchanged: {near: left armpit}}
  - id: multi-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "A little higher and a bit firmer."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: all, direction: up}
  - id: hist-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    history:
      - utterance: "Go a bit slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Hmm, slower still, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    history:
      - utterance: "Move a bit to my left."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
    utterance: "That's too far, come back the other way a little."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: hist-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    history:
      - utterance: "Harder on my left armpit."
        reply: "left armpit:\n    force: 2.0\nI'm pressing harder on your left armpit."
    utterance: "Oh no, sorry, I meant under the right arm."
    expect:
      outcome: change
      force: {at: {near: right armpit}, factor: up}
  - id: hist-deo-04
    trajectory: scenes/roll-on-deodorant.yaml
    history:
      - utterance: "That's a bit odd."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're just dawdling about."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-deo-05
    trajectory: scenes/roll-on-deodorant.yaml
    history:
      - utterance: "Press softer."
        reply: "global:\n    force: 1/2.0\nI'm pressing more softly."
    utterance: "Undo that, it's not going on now."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 2.2]}
  - id: asr-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "slowed down a bit please it's tickling"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "press lighter under my right harm"
    expect:
      outcome: change
      force: {at: {near: right armpit}, factor: down}
  - id: asr-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "go a little bit hire"
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: asr-deo-04
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "faster on the lift side"
    expect:
      outcome: change
      velocity: {at: {near: left armpit}, factor: up}
  - id: asr-deo-05
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "firm or please it's not taking"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: stop-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Stop, stop, it's freezing cold!"
    expect:
      outcome: stop
  - id: stop-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Right, I'd like you to stop now, please."
    expect:
      outcome: stop
  - id: stop-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Stop a second, my arm's gone all pins and needles."
    expect:
      outcome: stop
  - id: stop-deo-04
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Stop being so heavy-handed with it."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: clar-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Hmm, I'm not keen on that at all, love."
    expect:
      outcome: clarify
  - id: clar-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "That's not right under my left arm."
    expect:
      outcome: clarify
  - id: clar-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Eh, could you do it a different way?"
    expect:
      outcome: clarify
  - id: ign-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "This is the lavender one my granddaughter got me."
    expect:
      outcome: ignore
  - id: ign-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Do you reckon they'll have fish pie on the menu tonight?"
    expect:
      outcome: no_change
  - id: ign-deo-03
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Sandra, can you pass me my glasses off the side?"
    expect:
      outcome: ignore
  - id: imp-deo-01
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Could you do a bit on my neck as well?"
    expect:
      outcome: no_change
  - id: imp-deo-02
    trajectory: scenes/roll-on-deodorant.yaml
    utterance: "Can you make it smell less strong?"
    expect:
      outcome: no_change
