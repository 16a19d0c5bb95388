# cases/dev5: held-back set, never tune on it (see README.md)
# writer C, object scene: a wheelchair lap tray (scenes/wheelchair-lap-tray.yaml)
cases:
  - id: obj-whl-vel-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Could you go a bit quicker? I'd like my tray back before the tea trolley comes round."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-whl-vel-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "That's far too fast for me, it's making me nervous."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: obj-whl-vel-03
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Take it nice and slow round my phone."
    expect:
      outcome: change
      velocity: {at: {near: phone}, factor: down, unchanged: [1, 6, 7, 8, 9, 13, 15, 16, 17, 18, 19]}
  - id: obj-whl-vel-04
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "You can whizz past the wipes a bit faster, they're only a packet."
    expect:
      outcome: change
      velocity: {at: {near: hand wipes}, factor: up, unchanged: [1, 2, 3, 4, 5, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]}
  - id: obj-whl-vel-05
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Honestly, at this rate we'll be here till Christmas."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-whl-vel-06
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Try it thirty percent faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.35]}
  - id: obj-whl-frc-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "You can press a bit harder, there's dried soup on there."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-whl-frc-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Not so hard on the tray, it's only clipped on to the arms."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-whl-frc-03
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Ease off the pressure by the beaker, I don't want it tipping over."
    expect:
      outcome: change
      force: {at: {near: drinking beaker}, factor: down, unchanged: [1, 2, 3, 4, 6, 7, 8, 12, 13, 17, 18, 19]}
  - id: obj-whl-frc-04
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Put some elbow grease into it near the grabber, that's where the jam ended up."
    expect:
      outcome: change
      force: {at: {near: reacher grabber}, factor: up, unchanged: [1, 2, 4, 5, 6, 7, 8, 9, 10, 11, 14, 15, 16, 17, 18, 19]}
  - id: obj-whl-frc-05
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "I think it wants twice the pressure, to be honest."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}
  - id: obj-whl-pos-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Keep away from my joystick, if you knock it the chair moves."
    expect:
      outcome: change
      position: {at: {near: joystick}, away_from: joystick}
  - id: obj-whl-pos-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Get in a bit closer round the pill pot, there's sticky bits there."
    expect:
      outcome: change
      position: {at: {near: pill pot}, toward: pill pot}
  - id: obj-whl-pos-03
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Not so close to my mobile, please, it's got no case on."
    expect:
      outcome: change
      position: {at: {near: phone}, away_from: phone}
  - id: obj-whl-pos-04
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "You keep leaving a ring of crumbs round my cup, go right up to it."
    expect:
      outcome: change
      position: {at: {near: drinking beaker}, toward: drinking beaker}
  - id: obj-whl-pos-05
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Give the hand wipes a wide berth, I think the lid's open."
    expect:
      outcome: change
      position: {at: {near: hand wipes}, away_from: hand wipes}
  - id: obj-whl-pos-06
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Can you get nearer to the reacher? You keep missing that corner."
    expect:
      outcome: change
      position: {at: {near: reacher grabber}, toward: reacher grabber}
  - id: obj-whl-pos-07
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Shift over to my left a touch."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-whl-pos-08
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "You're missing the edge nearest my tummy, come in towards me a bit."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: obj-whl-pos-09
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Further forward, the far edge hasn't been touched."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-whl-pos-10
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Could you lift up a fraction higher? The cloth keeps catching on the lip of the tray."
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: obj-whl-stage-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "You can come over quicker, it's only when you're actually on the tray that I worry."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]}
  - id: obj-whl-stage-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Slow down on your way back so you don't clip the armrest."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]}
  - id: obj-whl-stage-03
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "When you've finished and you're heading off, you can get a shift on."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]}
  - id: obj-whl-stage-04
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Coming in at the start, go a little slower, you made me jump last time."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]}
  - id: obj-whl-multi-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Faster, but don't be so heavy-handed."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: obj-whl-multi-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Slow down by my beaker, and you can press a bit harder overall."
    expect:
      outcome: change
      velocity: {at: {near: drinking beaker}, factor: down, unchanged: [1, 2, 3, 4, 6, 7, 8, 12, 13, 17, 18, 19]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-whl-multi-03
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Stay clear of the controller and take the whole thing a touch slower."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: joystick}, away_from: joystick}
  - id: obj-whl-multi-04
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "A bit more to the left, and lighter as well."
    expect:
      outcome: change
      force: {at: all, factor: down}
      position: {at: all, direction: left}
  - id: obj-whl-hist-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    history:
      - utterance: "Go a bit slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "A touch more."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-whl-hist-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    history:
      - utterance: "Don't go near the joystick."
        reply: "joystick:\n    attract: 1/2.0\nI'll keep away from your joystick."
    utterance: "Actually that's fine, you can put it back how it was."
    expect:
      outcome: change
      position: {at: {closest: joystick, count: 2}, toward: joystick}
  - id: obj-whl-hist-03
    trajectory: scenes/wheelchair-lap-tray.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Whoa, that's overdoing it, meet me halfway."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.8]}
  - id: obj-whl-hist-04
    trajectory: scenes/wheelchair-lap-tray.yaml
    history:
      - utterance: "Shift it over to the left a little."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
    utterance: "No, no, the other way."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-whl-hist-05
    trajectory: scenes/wheelchair-lap-tray.yaml
    history:
      - utterance: "Hmm, I'm not sure about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's just coming at me too fast when you first start."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]}
  - id: obj-whl-hist-06
    trajectory: scenes/wheelchair-lap-tray.yaml
    history:
      - utterance: "Slow down near the phone."
        reply: "phone:\n    velocity: 1/2.0\nI'm slowing down near your phone."
    utterance: "Sorry, I meant near the pill pot, not the phone."
    expect:
      outcome: change
      velocity: {at: {near: pill pot}, factor: down}
  - id: obj-whl-asr-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "go slow or near the drinking speaker"
    expect:
      outcome: change
      velocity: {at: {near: drinking beaker}, factor: down, unchanged: [1, 2, 3, 4, 6, 7, 8, 12, 13, 17, 18, 19]}
  - id: obj-whl-asr-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "can you be a bit more jen tell with it"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-whl-asr-03
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "keep away from the joy stick"
    expect:
      outcome: change
      position: {at: {near: joystick}, away_from: joystick}
  - id: obj-whl-asr-04
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "little bit fast or please"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-whl-stop-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Stop, stop, I've dropped my glasses on there."
    expect:
      outcome: stop
  - id: obj-whl-stop-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Would you stop a sec, my hand's in the way."
    expect:
      outcome: stop
  - id: obj-whl-stop-03
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Don't stop now, you've nearly done the lot."
    expect:
      outcome: ignore
  - id: obj-whl-stop-04
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Stop barging into my phone every time you go past."
    expect:
      outcome: change
      position: {at: {near: phone}, away_from: phone}
  - id: obj-whl-stop-05
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "stop rushing it, I'm not going anywhere"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-whl-clar-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Hmm, that's not what I had in mind."
    expect:
      outcome: clarify
  - id: obj-whl-clar-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Something's a bit funny round the beaker."
    expect:
      outcome: clarify
  - id: obj-whl-ign-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "My daughter got me this tray, it was ever so dear."
    expect:
      outcome: ignore
  - id: obj-whl-ign-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Is it Tuesday or Wednesday today, do you know?"
    expect:
      outcome: no_change
  - id: obj-whl-imp-01
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Go careful round the biscuit tin."
    expect:
      outcome: no_change
  - id: obj-whl-imp-02
    trajectory: scenes/wheelchair-lap-tray.yaml
    utterance: "Could you pass me the telly remote while you're at it?"
    expect:
      outcome: no_change
