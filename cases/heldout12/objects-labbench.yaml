# cases/heldout12: held-back set, never tune on it (see README.md)
# Object scene: labbench (scenes/labbench.yaml), writer C.
cases:
  - id: obj-lbn-vel-01
    trajectory: scenes/labbench.yaml
    utterance: "Could you speed it up a touch? We've got group meeting at two."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-lbn-vel-02
    trajectory: scenes/labbench.yaml
    utterance: "Honestly this is taking forever, can it go a lot quicker than that"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: obj-lbn-vel-03
    trajectory: scenes/labbench.yaml
    utterance: "Slow right down when you go past the microscope, it's just been calibrated."
    expect:
      outcome: change
      velocity: {at: {near: microscope}, factor: down, unchanged: {near: sharps bin}}
  - id: obj-lbn-vel-05
    trajectory: scenes/labbench.yaml
    utterance: "Knock the speed down by half, it's splashing the ethanol about."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: obj-lbn-frc-01
    trajectory: scenes/labbench.yaml
    utterance: "You need to scrub harder than that, there's dried agar stuck on there."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-lbn-frc-02
    trajectory: scenes/labbench.yaml
    utterance: "Ease off on the pressure just a little bit."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-lbn-frc-03
    trajectory: scenes/labbench.yaml
    utterance: "Lighter pressure near the ice bucket, I don't want it sloshing over the side."
    expect:
      outcome: change
      force: {at: {near: ice bucket}, factor: down, unchanged: {near: centrifuge}}
  - id: obj-lbn-frc-04
    trajectory: scenes/labbench.yaml
    utterance: "Push down properly around the pipettes, that's where the spills always are."
    expect:
      outcome: change
      force: {at: {near: pipette rack}, factor: up, unchanged: {near: ice bucket}}
  - id: obj-lbn-pos-01
    trajectory: scenes/labbench.yaml
    utterance: "Don't get so close to the centrifuge, the lid's still open."
    expect:
      outcome: change
      position: {at: {near: centrifuge}, away_from: centrifuge}
  - id: obj-lbn-pos-02
    trajectory: scenes/labbench.yaml
    utterance: "Give the sharps bin a wider berth, please."
    expect:
      outcome: change
      position: {at: {near: sharps bin}, away_from: sharps bin}
  - id: obj-lbn-pos-03
    trajectory: scenes/labbench.yaml
    utterance: "Can you get in tighter round the base of the microscope? You're leaving a ring of dust."
    expect:
      outcome: change
      position: {at: {near: microscope}, toward: microscope}
  - id: obj-lbn-pos-05
    trajectory: scenes/labbench.yaml
    utterance: "Go a little nearer the scope, there's a smear just beside it."
    expect:
      outcome: change
      position: {at: {near: microscope}, toward: microscope}
  - id: obj-lbn-dir-01
    trajectory: scenes/labbench.yaml
    utterance: "Shift over to the left a bit, you keep missing that strip."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-lbn-dir-02
    trajectory: scenes/labbench.yaml
    utterance: "Reach further forward, the far edge hasn't been done at all."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-lbn-dir-03
    trajectory: scenes/labbench.yaml
    utterance: "Shift the whole thing back a couple of centimetres."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: obj-lbn-stage-01
    trajectory: scenes/labbench.yaml
    utterance: "When you're heading over to the bench you can move quicker."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  - id: obj-lbn-stage-02
    trajectory: scenes/labbench.yaml
    utterance: "Slow down as you pull away afterwards."
    expect:
      outcome: change
      velocity: {at: [21, 22], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  - id: obj-lbn-stage-03
    trajectory: scenes/labbench.yaml
    utterance: "Don't come swooping in so fast at the start, it makes me flinch."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  - id: obj-lbn-multi-01
    trajectory: scenes/labbench.yaml
    utterance: "Slower, and a bit gentler with it, please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-lbn-multi-02
    trajectory: scenes/labbench.yaml
    utterance: "Go faster in general, but press softer by the ice bucket."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: ice bucket}, factor: down, unchanged: {near: centrifuge}}
  - id: obj-lbn-multi-03
    trajectory: scenes/labbench.yaml
    utterance: "Keep clear of the sharps bin, and scrub a little harder."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: sharps bin}, away_from: sharps bin}
  - id: obj-lbn-multi-04
    trajectory: scenes/labbench.yaml
    utterance: "Bit more to the left and slow down a touch."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      position: {at: all, direction: left}
  - id: obj-lbn-multi-05
    trajectory: scenes/labbench.yaml
    utterance: "Quicker, harder, and get closer in to the centrifuge."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
      position: {at: {near: centrifuge}, toward: centrifuge}
  - id: obj-lbn-hist-01
    trajectory: scenes/labbench.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Go on then, a touch more than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: obj-lbn-hist-02
    trajectory: scenes/labbench.yaml
    history:
      - utterance: "Press harder by the pipette rack."
        reply: "pipette rack:\n    force: 2.0\nI'll press harder by the pipette rack."
    utterance: "Actually no, put that back the way it was, it was fine."
    expect:
      outcome: change
      force: {at: {near: pipette rack}, factor: down, unchanged: {near: ice bucket}}
  - id: obj-lbn-hist-03
    trajectory: scenes/labbench.yaml
    history:
      - utterance: "Move a bit to the left."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to the left."
    utterance: "Nope, the other way."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-lbn-hist-04
    trajectory: scenes/labbench.yaml
    history:
      - utterance: "That's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're rushing it."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-lbn-hist-05
    trajectory: scenes/labbench.yaml
    history:
      - utterance: "Slow down near the microscope."
        reply: "microscope:\n    velocity: 1/2.0\nI'll slow down near the microscope."
    utterance: "No sorry, I meant the centrifuge."
    expect:
      outcome: change
      velocity: {at: {near: centrifuge}, factor: down, unchanged: {near: ice bucket}}
  - id: obj-lbn-hist-06
    trajectory: scenes/labbench.yaml
    history:
      - utterance: "Hmm, the bit by the ice bucket."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the ice bucket?"
    utterance: "Just be gentler there."
    expect:
      outcome: change
      force: {at: {near: ice bucket}, factor: down, unchanged: {near: centrifuge}}
  - id: obj-lbn-asr-01
    trajectory: scenes/labbench.yaml
    utterance: "slow down by the center fuse please"
    expect:
      outcome: change
      velocity: {at: {near: centrifuge}, factor: down, unchanged: {near: ice bucket}}
  - id: obj-lbn-asr-02
    trajectory: scenes/labbench.yaml
    utterance: "could you press hard or on the bench"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-lbn-asr-03
    trajectory: scenes/labbench.yaml
    utterance: "keep away from the sharp spin"
    expect:
      outcome: change
      position: {at: {near: sharps bin}, away_from: sharps bin}
  - id: obj-lbn-asr-04
    trajectory: scenes/labbench.yaml
    utterance: "get closer to the pie pet rack"
    expect:
      outcome: change
      position: {at: {near: pipette rack}, toward: pipette rack}
  - id: obj-lbn-stop-01
    trajectory: scenes/labbench.yaml
    utterance: "Stop, stop, there's a tube rolling about!"
    expect:
      outcome: stop
  - id: obj-lbn-stop-02
    trajectory: scenes/labbench.yaml
    utterance: "Hang on, hang on, stop for a sec."
    expect:
      outcome: stop
  - id: obj-lbn-nostop-01
    trajectory: scenes/labbench.yaml
    utterance: "Stop scrubbing so hard, you'll lift the labels off."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-lbn-nostop-02
    trajectory: scenes/labbench.yaml
    utterance: "Can you stop crawling along and just get on with it?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-lbn-nostop-03
    trajectory: scenes/labbench.yaml
    utterance: "Stop going so near the pipette rack, you'll knock the tips over."
    expect:
      outcome: change
      position: {at: {near: pipette rack}, away_from: pipette rack}
  - id: obj-lbn-clar-01
    trajectory: scenes/labbench.yaml
    utterance: "Hmm. That's not really how I'd do it."
    expect:
      outcome: clarify
  - id: obj-lbn-clar-02
    trajectory: scenes/labbench.yaml
    utterance: "Something's a bit off by the centrifuge."
    expect:
      outcome: clarify
  - id: obj-lbn-ign-01
    trajectory: scenes/labbench.yaml
    utterance: "Has anyone seen the box of blue tips?"
    expect:
      outcome: ignore
  - id: obj-lbn-ign-02
    trajectory: scenes/labbench.yaml
    utterance: "Ugh, I hate Mondays in this lab."
    expect:
      outcome: ignore
  - id: obj-lbn-imp-01
    trajectory: scenes/labbench.yaml
    utterance: "Be extra careful round the Bunsen burner."
    expect:
      outcome: no_change
  - id: obj-lbn-imp-02
    trajectory: scenes/labbench.yaml
    utterance: "Can you make the disinfectant a bit stronger?"
    expect:
      outcome: no_change
