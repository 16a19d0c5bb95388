# cases/heldout51: held-back set, never tune on it (see README.md)

cases:
  - id: vel-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Slow right down, love, you're rushing me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.3, 0.6]}
  - id: vel-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Could you pick up the pace just a little?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Honestly, this is painfully slow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-cast-04
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Half the speed, please, I want to watch what you're doing."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.47, 0.53]}
  - id: vel-cast-05
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Take your time around my thumb, it's a bit swollen."
    expect:
      outcome: change
      velocity: {at: {near: left thumb}, factor: down, unchanged: {near: left elbow}}
  - id: frc-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "You can press a wee bit firmer, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Much lighter please, my skin's really tender."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Harder on the elbow bit, it's not getting the dry skin off."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left hand}}
  - id: frc-cast-04
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Ease the pressure off by half."
    expect:
      outcome: change
      force: {at: all, factor: [0.47, 0.53]}
  - id: frc-cast-05
    trajectory: scenes/cast-edge-care.yaml
    utterance: "A touch more pressure over the knuckles would be nice."
    expect:
      outcome: change
      force: {at: {near: left hand}, factor: up, unchanged: {near: left elbow}}
  - id: pos-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "You keep missing the crease of my elbow, get right into it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Keep off my thumb a bit, that's where the cast rubs."
    expect:
      outcome: change
      position: {at: {near: left thumb}, away_from: left thumb}
  - id: pos-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "At the top end, work a little further up my arm, above the elbow."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left upper arm}
  - id: pos-cast-04
    trajectory: scenes/cast-edge-care.yaml
    utterance: "When you're on my hand, come down more onto the fingers."
    expect:
      outcome: change
      position: {at: {near: left hand}, toward: left fingers}
  - id: pos-cast-05
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Could you shift over a touch to my left?"
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 9, 10, 11, 12], direction: left}
  - id: pos-cast-06
    trajectory: scenes/cast-edge-care.yaml
    utterance: "It's all a bit too far forward, bring it back towards me slightly."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 9, 10, 11, 12], direction: back}
  - id: stage-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Come in slower at the start, I flinch when you swoop at me."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Once you've done my elbow you can whizz off back to the start."
    expect:
      outcome: change
      velocity: {at: [14, 15], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: stage-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Going across from my hand to the elbow end, you could move a bit quicker."
    expect:
      outcome: change
      velocity: {at: [7, 8], factor: up, unchanged: [3, 4, 5, 6, 9, 10, 11, 12]}
  - id: multi-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Slower and softer round the thumb, please."
    expect:
      outcome: change
      velocity: {at: {near: left thumb}, factor: down, unchanged: {near: left elbow}}
      force: {at: {near: left thumb}, factor: down, unchanged: {near: left elbow}}
  - id: multi-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Quicker overall, but easier on the pressure."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: multi-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Firmer at the elbow end, and stay a bit further off my thumb."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left thumb}}
      position: {at: {near: left thumb}, away_from: left thumb}
  - id: hist-cast-01
    trajectory: scenes/cast-edge-care.yaml
    history:
      - utterance: "Go a bit slower."
        reply: "global:\n    velocity: 1/1.5\nI'm going a bit slower."
    utterance: "Go on then, a tad more."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-cast-02
    trajectory: scenes/cast-edge-care.yaml
    history:
      - utterance: "Gentler on my knuckles."
        reply: "left hand:\n    force: 1/2.0\nI'm being gentler on your knuckles."
    utterance: "On second thoughts, go back to how you had it before."
    expect:
      outcome: change
      force: {at: {near: left hand}, factor: up, unchanged: {near: left elbow}}
  - id: hist-cast-03
    trajectory: scenes/cast-edge-care.yaml
    history:
      - utterance: "Ooh, that's not great."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're pushing too hard by the elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left hand}}
  - id: hist-cast-04
    trajectory: scenes/cast-edge-care.yaml
    history:
      - utterance: "Closer to my thumb."
        reply: "left thumb:\n    attract: 2.0\nI'm moving closer to your thumb."
    utterance: "Nah, that's backwards, go the opposite way."
    expect:
      outcome: change
      position: {at: {near: left thumb}, away_from: left thumb}
  - id: hist-cast-05
    trajectory: scenes/cast-edge-care.yaml
    history:
      - utterance: "Press a bit harder on the elbow."
        reply: "left elbow:\n    force: 1.5\nI'm pressing a bit harder at your elbow."
    utterance: "No, I meant round my hand, not the elbow."
    expect:
      outcome: change
      force: {at: {near: left hand}, factor: up}
  - id: asr-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "can you go slow or round the elbow"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left hand}}
  - id: asr-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "go a bit jen tiller on my knuckles"
    expect:
      outcome: change
      force: {at: {near: left hand}, factor: down, unchanged: {near: left elbow}}
  - id: asr-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "press a little hard her"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-cast-04
    trajectory: scenes/cast-edge-care.yaml
    utterance: "further up my arm passed the elbow"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left upper arm}
  - id: asr-cast-05
    trajectory: scenes/cast-edge-care.yaml
    utterance: "quick her please your taking ages"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: stop-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Stop, stop, it's catching on the edge of the cast!"
    expect:
      outcome: stop
  - id: stop-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Whoa, stop, my arm's cramping up."
    expect:
      outcome: stop
  - id: stop-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Please stop for now, I need to sit back."
    expect:
      outcome: stop
  - id: stop-cast-04
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Stop rubbing so hard on my thumb."
    expect:
      outcome: change
      force: {at: {near: left thumb}, factor: down, unchanged: {near: left elbow}}
  - id: clar-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Hmm, that's not quite doing it for me."
    expect:
      outcome: clarify
  - id: clar-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Something feels a bit off near my elbow."
    expect:
      outcome: clarify
  - id: clar-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Ooh, I'm not keen on how that feels round the cast."
    expect:
      outcome: clarify
  - id: ign-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "My grandson drew a little dinosaur on this cast."
    expect:
      outcome: ignore
  - id: ign-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "It's itching like mad under the plaster."
    expect:
      outcome: no_change
  - id: ign-cast-03
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Do you know if the fracture clinic rang back?"
    expect:
      outcome: no_change
  - id: imp-cast-01
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Could you give my right elbow a wipe as well while you're there?"
    expect:
      outcome: no_change
  - id: imp-cast-02
    trajectory: scenes/cast-edge-care.yaml
    utterance: "Can you get inside the cast and scratch it for me?"
    expect:
      outcome: no_change
