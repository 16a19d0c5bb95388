# cases/heldout24: held-back set, never tune on it (see README.md)
cases:
  - id: obj-hwl-vel-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "You can go a fair bit quicker on the wall, it's only scuff marks."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-hwl-vel-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Slow it down by half, I want to watch how you do it."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.47, 0.53]}
  - id: obj-hwl-vel-03
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Take the bit round the thermostat nice and slowly."
    expect:
      outcome: change
      velocity: {at: {near: heating thermostat}, factor: down, unchanged: {near: light switch}}
  - id: obj-hwl-frc-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Press harder, those black marks from the hoover aren't coming off."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-hwl-frc-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "You're leaning on the wall ever so heavily, ease off a touch."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-hwl-frc-03
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Don't press so hard on the alarm keypad, you'll set the buttons off."
    expect:
      outcome: change
      force: {at: {near: alarm keypad}, factor: down, unchanged: {near: heating thermostat}}
  - id: obj-hwl-pos-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Go in closer to the coat hooks, there's a grubby patch all round them."
    expect:
      outcome: change
      position: {at: {near: coat hooks}, toward: coat hooks}
  - id: obj-hwl-pos-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Get nearer the light switch, that's where all the fingerprints are."
    expect:
      outcome: change
      position: {at: {near: light switch}, toward: light switch}
  - id: obj-hwl-pos-03
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Give the barometer a wide berth, it's only hanging on a nail."
    expect:
      outcome: change
      position: {at: {near: barometer}, away_from: barometer}
  - id: obj-hwl-pos-04
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Keep your distance from the thermostat, I don't want the heating knocked up to thirty."
    expect:
      outcome: change
      position: {at: {near: heating thermostat}, away_from: heating thermostat}
  - id: obj-hwl-dir-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "A smidge higher, there's a mark just above where you're wiping."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21], direction: up}
  - id: obj-hwl-dir-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Lower down a bit, the worst of it is near the skirting board."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21], direction: down}
  - id: obj-hwl-dir-03
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Shuffle along to your left a few centimetres."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21], direction: left}
  - id: obj-hwl-stage-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Come up to the wall more slowly, you made me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]}
  - id: obj-hwl-stage-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "When you've done, back off from the wall a lot slower."
    expect:
      outcome: change
      velocity: {at: [22, 23], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]}
  - id: obj-hwl-stage-03
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Speed up on the way over, it's the wiping bit that needs care."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]}
  - id: obj-hwl-multi-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Faster and firmer, honestly, it's a wall, not a baby."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: obj-hwl-multi-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "A little slower overall, and steer clear of the alarm keypad."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: alarm keypad}, away_from: alarm keypad}
  - id: obj-hwl-multi-03
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Go gentler near the light switch and get closer to the coat hooks."
    expect:
      outcome: change
      force: {at: {near: light switch}, factor: down, unchanged: {near: alarm keypad}}
      position: {at: {near: coat hooks}, toward: coat hooks}
  - id: obj-hwl-hist-01
    trajectory: scenes/hallway-wall-wiping.yaml
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Harder again, it's still not shifting."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-hwl-hist-02
    trajectory: scenes/hallway-wall-wiping.yaml
    history:
      - utterance: "Keep away from the barometer."
        reply: "barometer:\n    attract: 1/2.0\nI'll keep away from the barometer."
    utterance: "Scrap that, you can go back to how you were doing it."
    expect:
      outcome: change
      position: {at: {closest: barometer, count: 2}, toward: barometer}
  - id: obj-hwl-hist-03
    trajectory: scenes/hallway-wall-wiping.yaml
    history:
      - utterance: "Move up a little."
        reply: "global:\n    shift:\n        up: 0.02\nI'm moving up a little."
    utterance: "Go on, a tiny bit more than that."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21], direction: up}
  - id: obj-hwl-hist-04
    trajectory: scenes/hallway-wall-wiping.yaml
    history:
      - utterance: "That doesn't look right by the switch."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the light switch?"
    utterance: "You're going too fast there, slow it down."
    expect:
      outcome: change
      velocity: {at: {near: light switch}, factor: down, unchanged: {near: heating thermostat}}
  - id: obj-hwl-asr-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "go slower round the thermos that"
    expect:
      outcome: change
      velocity: {at: {near: heating thermostat}, factor: down, unchanged: {near: light switch}}
  - id: obj-hwl-asr-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "keep off the lights which please"
    expect:
      outcome: change
      position: {at: {near: light switch}, away_from: light switch}
  - id: obj-hwl-asr-03
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "press harder buy the coat hoops"
    expect:
      outcome: change
      force: {at: {near: coat hooks}, factor: up, unchanged: {near: light switch}}
  - id: obj-hwl-asr-04
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "can you go a bit fast her on this wall"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-hwl-stop-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Stop, stop, the barometer's swinging!"
    expect:
      outcome: stop
  - id: obj-hwl-stop-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Right, stop please, someone's at the door."
    expect:
      outcome: stop
  - id: obj-hwl-stop-03
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Stop going so close to the coat hooks, my good coat's hanging there."
    expect:
      outcome: change
      position: {at: {near: coat hooks}, away_from: coat hooks}
  - id: obj-hwl-stop-04
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Stop pushing so hard round the light switch, the cover's loose."
    expect:
      outcome: change
      force: {at: {near: light switch}, factor: down, unchanged: {near: heating thermostat}}
  - id: obj-hwl-clar-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Ooh, I don't like the look of that."
    expect:
      outcome: clarify
  - id: obj-hwl-clar-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "It's not right by the alarm panel."
    expect:
      outcome: clarify
  - id: obj-hwl-ign-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "This hallway hasn't been painted since my husband passed."
    expect:
      outcome: ignore
  - id: obj-hwl-ign-02
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Was that the postman? I'm expecting a parcel from my niece."
    expect:
      outcome: ignore
  - id: obj-hwl-imp-01
    trajectory: scenes/hallway-wall-wiping.yaml
    utterance: "Could you repaint the scuffed bit while you're at it?"
    expect:
      outcome: no_change
