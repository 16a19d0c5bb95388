# cases/heldout25: held-back set, never tune on it (see README.md)
cases:
  - id: obj-ovn-vel-01
    trajectory: scenes/oven-door.yaml
    utterance: "Slow it right down, will you, you're flinging grease everywhere."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-ovn-vel-02
    trajectory: scenes/oven-door.yaml
    utterance: "You could go a fraction faster, love."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-ovn-vel-03
    trajectory: scenes/oven-door.yaml
    utterance: "Take your time going past the clock, it's easy to knock the settings."
    expect:
      outcome: change
      velocity: {at: {near: oven clock}, factor: down, unchanged: {near: tea towel}}
  - id: obj-ovn-vel-04
    trajectory: scenes/oven-door.yaml
    utterance: "Can you do it at double the speed? It's only a quick once-over today."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: obj-ovn-frc-01
    trajectory: scenes/oven-door.yaml
    utterance: "Give it a proper scrub, that grease is baked on."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-ovn-frc-02
    trajectory: scenes/oven-door.yaml
    utterance: "Ever so slightly less pressure, it's only glass."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-ovn-frc-03
    trajectory: scenes/oven-door.yaml
    utterance: "Be gentle round the temperature dial, it comes off if you look at it."
    expect:
      outcome: change
      force: {at: {near: temperature dial}, factor: down, unchanged: {near: oven clock}}
  - id: obj-ovn-frc-04
    trajectory: scenes/oven-door.yaml
    utterance: "Push a bit harder just under the door handle, that's where all the fingerprints are."
    expect:
      outcome: change
      force: {at: {near: door handle}, factor: up, unchanged: [18, 19, 20, 21, 22]}
  - id: obj-ovn-pos-01
    trajectory: scenes/oven-door.yaml
    utterance: "Come in closer to the door handle, there's gunk right up against it."
    expect:
      outcome: change
      position: {at: {near: door handle}, toward: door handle}
  - id: obj-ovn-pos-02
    trajectory: scenes/oven-door.yaml
    utterance: "Mind the tea towel, you'll have it on the floor."
    expect:
      outcome: change
      position: {at: {near: tea towel}, away_from: tea towel}
  - id: obj-ovn-pos-03
    trajectory: scenes/oven-door.yaml
    utterance: "Don't go so near the temperature dial or you'll turn the oven on."
    expect:
      outcome: change
      position: {at: {near: temperature dial}, away_from: temperature dial}
  - id: obj-ovn-pos-04
    trajectory: scenes/oven-door.yaml
    utterance: "A little higher, you're missing the top strip of the glass."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26], direction: up}
  - id: obj-ovn-pos-05
    trajectory: scenes/oven-door.yaml
    utterance: "Can you work more over to the left? That side's still smeary."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26], direction: left}
  - id: obj-ovn-stage-01
    trajectory: scenes/oven-door.yaml
    utterance: "When you're coming in, go slower, I'm stood right next to it."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  - id: obj-ovn-stage-02
    trajectory: scenes/oven-door.yaml
    utterance: "Once you're done, whizz back out of the way quicker, I need to get at the oven."
    expect:
      outcome: change
      velocity: {at: [27, 28], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  - id: obj-ovn-multi-01
    trajectory: scenes/oven-door.yaml
    utterance: "Harder and quicker, it's absolutely filthy."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: obj-ovn-multi-02
    trajectory: scenes/oven-door.yaml
    utterance: "Bit faster overall, but careful with the tea towel, keep off it."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: tea towel}, away_from: tea towel}
  - id: obj-ovn-multi-03
    trajectory: scenes/oven-door.yaml
    utterance: "Go gently near the clock and slow down by the temperature dial."
    expect:
      outcome: change
      velocity: {at: {near: temperature dial}, factor: down, unchanged: {near: oven clock}}
      force: {at: {near: oven clock}, factor: down, unchanged: {near: tea towel}}
  - id: obj-ovn-hist-01
    trajectory: scenes/oven-door.yaml
    history:
      - utterance: "Gentler on the glass."
        reply: "global:\n    force: 1/2.0\nI'm pressing more lightly."
    utterance: "Even lighter than that."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-ovn-hist-02
    trajectory: scenes/oven-door.yaml
    history:
      - utterance: "Slow down near the door handle."
        reply: "door handle:\n    velocity: 1/2.0\nI'll go slower by the door handle."
    utterance: "Undo that, it was fine round the handle before."
    expect:
      outcome: change
      velocity: {at: {near: door handle}, factor: up, unchanged: [18, 19, 20, 21, 22]}
  - id: obj-ovn-hist-03
    trajectory: scenes/oven-door.yaml
    history:
      - utterance: "Move away from the oven clock."
        reply: "oven clock:\n    attract: 1/2.0\nI'm keeping further from the oven clock."
    utterance: "No, the other way, it's filthy round the clock."
    expect:
      outcome: change
      position: {at: {closest: oven clock, count: 2}, toward: oven clock}
  - id: obj-ovn-hist-04
    trajectory: scenes/oven-door.yaml
    history:
      - utterance: "Something's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're pressing too hard on the glass."
    expect:
      outcome: change
      force: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22], factor: down}
  - id: obj-ovn-asr-01
    trajectory: scenes/oven-door.yaml
    utterance: "press harder just under the daw handle"
    expect:
      outcome: change
      force: {at: {near: door handle}, factor: up, unchanged: [18, 19, 20, 21, 22]}
  - id: obj-ovn-asr-02
    trajectory: scenes/oven-door.yaml
    utterance: "go slow a near the temper chair dial"
    expect:
      outcome: change
      velocity: {at: {near: temperature dial}, factor: down, unchanged: {near: oven clock}}
  - id: obj-ovn-asr-03
    trajectory: scenes/oven-door.yaml
    utterance: "lighter on the oven clog please"
    expect:
      outcome: change
      force: {at: {near: oven clock}, factor: down, unchanged: {near: tea towel}}
  - id: obj-ovn-asr-04
    trajectory: scenes/oven-door.yaml
    utterance: "a bit fast or please it's only smears"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-ovn-stop-01
    trajectory: scenes/oven-door.yaml
    utterance: "Stop, the timer's going off."
    expect:
      outcome: stop
  - id: obj-ovn-stop-02
    trajectory: scenes/oven-door.yaml
    utterance: "Please stop for now, I need to get the roast in."
    expect:
      outcome: stop
  - id: obj-ovn-stop-03
    trajectory: scenes/oven-door.yaml
    utterance: "You can stop fiddling about round the dial, just go past it quicker."
    expect:
      outcome: change
      velocity: {at: {near: temperature dial}, factor: up, unchanged: {near: oven clock}}
  - id: obj-ovn-stop-04
    trajectory: scenes/oven-door.yaml
    utterance: "Don't stop yet, there's still the control panel to do."
    expect:
      outcome: no_change
  - id: obj-ovn-clar-01
    trajectory: scenes/oven-door.yaml
    utterance: "Oh, that's not how I'd do it."
    expect:
      outcome: clarify
  - id: obj-ovn-clar-02
    trajectory: scenes/oven-door.yaml
    utterance: "Something's off around the door handle."
    expect:
      outcome: clarify
  - id: obj-ovn-ign-01
    trajectory: scenes/oven-door.yaml
    utterance: "Smells like someone's burnt the toast again."
    expect:
      outcome: ignore
  - id: obj-ovn-ign-02
    trajectory: scenes/oven-door.yaml
    utterance: "I'll put the kettle on when you're finished."
    expect:
      outcome: ignore
  - id: obj-ovn-imp-01
    trajectory: scenes/oven-door.yaml
    utterance: "Clean the inside of the oven as well while you're there."
    expect:
      outcome: no_change
  - id: obj-ovn-imp-02
    trajectory: scenes/oven-door.yaml
    utterance: "Get closer to the extractor fan, it's dripping."
    expect:
      outcome: no_change
