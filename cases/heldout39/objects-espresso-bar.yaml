# cases/heldout39: held-back set, never tune on it (see README.md)
cases:
  - id: obj-esp-vel-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "Blimey, get a move on, we open in ten minutes."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-esp-vel-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "Ease off the speed a tad, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-esp-vel-03
    trajectory: scenes/espresso-bar.yaml
    utterance: "Can you go at double that speed?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: obj-esp-vel-04
    trajectory: scenes/espresso-bar.yaml
    utterance: "Careful past the milk jug, go slower there, it's full to the brim."
    expect:
      outcome: change
      velocity: {at: {near: milk jug}, factor: down, unchanged: {near: coffee grinder}}
  - id: obj-esp-frc-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "Put some elbow grease into it, there's dried milk all over."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-esp-frc-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "You're being ever so heavy-handed, much lighter please."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-esp-frc-03
    trajectory: scenes/espresso-bar.yaml
    utterance: "Scrub harder on the mat, there's coffee caked into it."
    expect:
      outcome: change
      force: {at: {near: tamping mat}, factor: up, unchanged: {near: knock box}}
  - id: obj-esp-pos-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "Get right in under the drip tray, that's where the drips end up."
    expect:
      outcome: change
      position: {at: {near: drip tray}, toward: drip tray}
  - id: obj-esp-pos-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "You keep clipping the grinder, steer clear of it."
    expect:
      outcome: change
      position: {at: {near: coffee grinder}, away_from: coffee grinder}
  - id: obj-esp-pos-03
    trajectory: scenes/espresso-bar.yaml
    utterance: "A smidge more to the right, there's a coffee ring you keep missing."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-esp-pos-04
    trajectory: scenes/espresso-bar.yaml
    utterance: "Bring it back towards me a bit, nearer the edge of the counter."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: obj-esp-pos-05
    trajectory: scenes/espresso-bar.yaml
    utterance: "Can you hold it a bit higher up as you go?"
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: obj-esp-pos-06
    trajectory: scenes/espresso-bar.yaml
    utterance: "Shuffle over to the left a few centimetres."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-esp-stage-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "When you're coming in to start, do it more slowly."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-esp-stage-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "On the way out, once you've done, you can speed up."
    expect:
      outcome: change
      velocity: {at: [24], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-esp-multi-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "Quicker, and not so much pressure on the counter."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: obj-esp-multi-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "Go easy on the pressure by the syrup bottles, and a bit faster all round."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: syrup bottles}, factor: down, unchanged: {near: knock box}}
  - id: obj-esp-multi-03
    trajectory: scenes/espresso-bar.yaml
    utterance: "Closer to the knock box, and slow down a touch while you're at it."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: knock box}, toward: knock box}
  - id: obj-esp-hist-01
    trajectory: scenes/espresso-bar.yaml
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Go on then, a little more than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
  - id: obj-esp-hist-02
    trajectory: scenes/espresso-bar.yaml
    history:
      - utterance: "Slower near the grinder."
        reply: "coffee grinder:\n    velocity: 1/2.0\nI'll slow down near the grinder."
    utterance: "No, sorry, I meant by the knock box."
    expect:
      outcome: change
      velocity: {at: {near: knock box}, factor: down, unchanged: {near: milk jug}}
  - id: obj-esp-hist-03
    trajectory: scenes/espresso-bar.yaml
    history:
      - utterance: "That bit by the milk jug isn't right."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the milk jug?"
    utterance: "Give it a bit more room then."
    expect:
      outcome: change
      position: {at: {near: milk jug}, away_from: milk jug}
  - id: obj-esp-hist-04
    trajectory: scenes/espresso-bar.yaml
    history:
      - utterance: "Press a lot harder."
        reply: "global:\n    force: 2.5\nI'm pressing a lot harder."
    utterance: "Too much, go back to how you had it."
    expect:
      outcome: change
      force: {at: all, factor: [0.3, 0.75]}
  - id: obj-esp-asr-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "go slow a round the knock blocks"
    expect:
      outcome: change
      velocity: {at: {near: knock box}, factor: down, unchanged: {near: milk jug}}
  - id: obj-esp-asr-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "gentler on the tapping mat"
    expect:
      outcome: change
      force: {at: {near: tamping mat}, factor: down, unchanged: {near: knock box}}
  - id: obj-esp-asr-03
    trajectory: scenes/espresso-bar.yaml
    utterance: "keep away from the coffee grind her please"
    expect:
      outcome: change
      position: {at: {near: coffee grinder}, away_from: coffee grinder}
  - id: obj-esp-asr-04
    trajectory: scenes/espresso-bar.yaml
    utterance: "less pressure near the trip tray"
    expect:
      outcome: change
      force: {at: {near: drip tray}, factor: down, unchanged: {near: sugar pot}}
  - id: obj-esp-stop-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "Whoa, stop, there's a customer's cup in the way!"
    expect:
      outcome: stop
  - id: obj-esp-stop-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "Stop now, please, I need to grab the portafilter."
    expect:
      outcome: stop
  - id: obj-esp-stop-03
    trajectory: scenes/espresso-bar.yaml
    utterance: "Stop dawdling, will you, there's a queue out the door."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-esp-clar-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "Eh, that's not quite it, pet."
    expect:
      outcome: clarify
  - id: obj-esp-clar-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "I don't like what it's doing round the sugar pot."
    expect:
      outcome: clarify
  - id: obj-esp-clar-03
    trajectory: scenes/espresso-bar.yaml
    utterance: "No no, not like that, love, that's not how we do it here."
    expect:
      outcome: clarify
  - id: obj-esp-ign-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "Two flat whites and a decaf latte for table four!"
    expect:
      outcome: ignore
  - id: obj-esp-ign-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "Has the milk delivery come yet, Dave?"
    expect:
      outcome: ignore
  - id: obj-esp-imp-01
    trajectory: scenes/espresso-bar.yaml
    utterance: "Give the steam wand a wipe while you're there."
    expect:
      outcome: no_change
  - id: obj-esp-imp-02
    trajectory: scenes/espresso-bar.yaml
    utterance: "Slow down near the cake stand, the scones are on it."
    expect:
      outcome: no_change
