# cases/heldout56: held-back set, never tune on it (see README.md)

cases:
  - id: obj-hbr-vel-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Could you slow it down, love? It's making me dizzy watching."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: obj-hbr-vel-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "You can pick up the pace a fair bit, the ward round starts soon."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: obj-hbr-vel-03
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Go a tad faster where the hand gel is."
    expect: {outcome: change, velocity: {at: {near: "hand gel"}, factor: [1.03, 1.7], unchanged: {near: "call button"}}}
  - id: obj-hbr-vel-04
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Go about twenty percent slower along the rail."
    expect: {outcome: change, velocity: {at: all, factor: [0.78, 0.86]}}
  - id: obj-hbr-frc-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "You're pressing far too hard on that rail, it's rattling the whole bed."
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.56]}}
  - id: obj-hbr-frc-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Give the controls a proper scrub, they're all sticky."
    expect: {outcome: change, force: {at: {near: "bed controls"}, factor: up, unchanged: {near: "IV pole"}}}
  - id: obj-hbr-frc-03
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "A little firmer on the rail, if you don't mind, it's grubby."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}
  - id: obj-hbr-pos-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Don't bump my drip stand."
    expect: {outcome: change, position: {at: {near: "IV pole"}, away_from: "IV pole"}}
  - id: obj-hbr-pos-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Get right in next to the call button, that's where all the hands go."
    expect: {outcome: change, position: {at: {near: "call button"}, toward: "call button"}}
  - id: obj-hbr-pos-03
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Could you shift over to the right slightly?"
    expect: {outcome: change, position: {at: all, direction: right}}
  - id: obj-hbr-pos-04
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "You're a touch too high, drop down a little."
    expect: {outcome: change, position: {at: all, direction: down}}
  - id: obj-hbr-pos-05
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Come forward an inch or so."
    expect: {outcome: change, position: {at: all, direction: forward}}
  - id: obj-hbr-pos-06
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Can you keep a bit further off the bag hook? The bag's hanging there."
    expect: {outcome: change, position: {at: {near: "catheter bag hook"}, away_from: "catheter bag hook"}}
  - id: obj-hbr-stage-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Take your time coming over, it makes me jumpy when you swoop in."
    expect: {outcome: change, velocity: {at: [2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}}
  - id: obj-hbr-stage-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Once you're done and pulling away, go as fast as you like."
    expect: {outcome: change, velocity: {at: [18], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}}
  - id: obj-hbr-multi-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Slower and gentler, please, I've got a drain in."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: down}}
  - id: obj-hbr-multi-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Go easy on the pressure by the call button and move a touch to the left."
    expect: {outcome: change, force: {at: {near: "call button"}, factor: down, unchanged: {near: "rail latch"}}, position: {at: all, direction: left}}
  - id: obj-hbr-multi-03
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Quicker overall, but stay clear of the latch, I don't want the side dropping."
    expect: {outcome: change, velocity: {at: all, factor: up}, position: {at: {near: "rail latch"}, away_from: "rail latch"}}
  - id: obj-hbr-hist-01
    trajectory: scenes/hospital-bed-rail.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Whoa, that's too much, back it off a little."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.95]}}
  - id: obj-hbr-hist-02
    trajectory: scenes/hospital-bed-rail.yaml
    history:
      - utterance: "Be gentler by the catheter bag hook."
        reply: "catheter bag hook:\n    force: 1/2.0\nI'm being gentler by the catheter bag hook."
    utterance: "Even softer than that, pet, it still tugs on the tube."
    expect: {outcome: change, force: {at: {near: "catheter bag hook"}, factor: down, unchanged: {near: "call button"}}}
  - id: obj-hbr-hist-03
    trajectory: scenes/hospital-bed-rail.yaml
    history:
      - utterance: "Move to the left a bit."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "Oops, no, I meant the other way."
    expect: {outcome: change, position: {at: all, direction: right}}
  - id: obj-hbr-hist-04
    trajectory: scenes/hospital-bed-rail.yaml
    history:
      - utterance: "It's not right near the bed controls."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the bed controls?"
    utterance: "You're going too fast over them."
    expect: {outcome: change, velocity: {at: {near: "bed controls"}, factor: down, unchanged: {near: "IV pole"}}}
  - id: obj-hbr-asr-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "slow down by the cold button"
    expect: {outcome: change, velocity: {at: {near: "call button"}, factor: down, unchanged: {near: "rail latch"}}}
  - id: obj-hbr-asr-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Keep away from the Catherine bag hook."
    expect: {outcome: change, position: {at: {near: "catheter bag hook"}, away_from: "catheter bag hook"}}
  - id: obj-hbr-asr-03
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "light her by the rail latch please"
    expect: {outcome: change, force: {at: {near: "rail latch"}, factor: down, unchanged: {near: "IV pole"}}}
  - id: obj-hbr-asr-04
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Slow down going past the ivy pole."
    expect: {outcome: change, velocity: {at: {near: "IV pole"}, factor: down, unchanged: {near: "rail latch"}}}
  - id: obj-hbr-stop-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Stop, stop, my hand's on the rail!"
    expect: {outcome: stop}
  - id: obj-hbr-stop-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Please stop for a minute, the doctor's here."
    expect: {outcome: stop}
  - id: obj-hbr-stop-03
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "You can stop pushing down so hard on the hand gel, it'll squirt everywhere."
    expect: {outcome: change, force: {at: {near: "hand gel"}, factor: down, unchanged: {near: "call button"}}}
  - id: obj-hbr-clar-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Ooh, I don't like that, not one bit."
    expect: {outcome: clarify}
  - id: obj-hbr-clar-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Something's a bit off round the call button."
    expect: {outcome: clarify}
  - id: obj-hbr-clar-03
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Can you do it some other way, love?"
    expect: {outcome: clarify}
  - id: obj-hbr-ign-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Nurse, could I have a cup of tea when you've got a minute?"
    expect: {outcome: ignore}
  - id: obj-hbr-ign-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "My daughter's bringing the grandkids in this afternoon."
    expect: {outcome: ignore}
  - id: obj-hbr-imp-01
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Watch out for my oxygen mask."
    expect: {outcome: no_change}
  - id: obj-hbr-imp-02
    trajectory: scenes/hospital-bed-rail.yaml
    utterance: "Go a bit slower near the bedside locker."
    expect: {outcome: no_change}
