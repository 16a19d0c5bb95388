# cases/heldout39: held-back set, never tune on it (see README.md)
cases:
  - id: obj-bsc-vel-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "You're going at it a bit fast for in here, can you slow it down?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-bsc-vel-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Could you pick up the pace just a touch? There's a queue for the hood."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-bsc-vel-03
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Honestly this is taking forever, go loads faster."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: obj-bsc-vel-04
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Take it slowly as you pass the pipette stand, the tips are loose in it."
    expect:
      outcome: change
      velocity: {at: {near: pipette stand}, factor: down, unchanged: {near: sharps bin}}
  - id: obj-bsc-frc-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Can you press a bit harder? There's a dried ring on the steel."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-bsc-frc-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Way too much pressure, you'll end up scratching the steel."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-bsc-frc-03
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Lighter round the tip boxes please, they're not clipped shut."
    expect:
      outcome: change
      force: {at: {near: tip box}, factor: down, unchanged: {near: waste beaker}}
  - id: obj-bsc-pos-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Get in closer to the tube rack, that's where the spills always are."
    expect:
      outcome: change
      position: {at: {near: tube rack}, toward: tube rack}
  - id: obj-bsc-pos-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "You're nearly knocking the sharps bin, give it a wider berth."
    expect:
      outcome: change
      position: {at: {near: sharps bin}, away_from: sharps bin}
  - id: obj-bsc-pos-03
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Shift the whole lot a little to the left, you're missing a strip along there."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-bsc-pos-04
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Reach a bit further forward, you're leaving a gap along the far edge."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-bsc-pos-05
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Lift up slightly, the cloth keeps catching on the front grille."
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: obj-bsc-pos-06
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Move it over to the right by about two centimetres."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-bsc-stage-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Come in slower when you first reach into the cabinet."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  - id: obj-bsc-stage-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Once you've finished wiping you can whizz back out a bit quicker."
    expect:
      outcome: change
      velocity: {at: [27], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  - id: obj-bsc-multi-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Slower, and a touch softer as well."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-bsc-multi-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Speed up generally, but press harder by the waste beaker, it's sticky there."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: waste beaker}, factor: up, unchanged: {near: tube rack}}
  - id: obj-bsc-multi-03
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Keep further from the spray bottle and go slower overall."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: spray bottle}, away_from: spray bottle}
  - id: obj-bsc-hist-01
    trajectory: scenes/biosafety-cabinet.yaml
    history:
      - utterance: "Go a bit faster."
        reply: "global:\n    velocity: 1.5\nI'm going a little faster."
    utterance: "Still a bit sluggish, bump it up again."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-bsc-hist-02
    trajectory: scenes/biosafety-cabinet.yaml
    history:
      - utterance: "Press harder near the tube rack."
        reply: "tube rack:\n    force: 2.0\nI'll press harder at the tube rack."
    utterance: "Ooh, no, I preferred it before, change that back."
    expect:
      outcome: change
      force: {at: {near: tube rack}, factor: down, unchanged: {near: sharps bin}}
  - id: obj-bsc-hist-03
    trajectory: scenes/biosafety-cabinet.yaml
    history:
      - utterance: "It's not right round the pipette stand."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the pipette stand?"
    utterance: "Just don't rush it there."
    expect:
      outcome: change
      velocity: {at: {near: pipette stand}, factor: down, unchanged: {near: sharps bin}}
  - id: obj-bsc-hist-04
    trajectory: scenes/biosafety-cabinet.yaml
    history:
      - utterance: "Shift left a little."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "Other way, sorry, I got my lefts and rights muddled."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-bsc-asr-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "be more gentle round the waist beaker"
    expect:
      outcome: change
      force: {at: {near: waste beaker}, factor: down, unchanged: {near: tip box}}
  - id: obj-bsc-asr-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "keep a wave from the sharp spin"
    expect:
      outcome: change
      position: {at: {near: sharps bin}, away_from: sharps bin}
  - id: obj-bsc-asr-03
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "you can go a wee bit quick her"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-bsc-asr-04
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "pressed less hard around the tube wreck"
    expect:
      outcome: change
      force: {at: {near: tube rack}, factor: down, unchanged: {near: sharps bin}}
  - id: obj-bsc-stop-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Stop, stop, the flask's about to tip!"
    expect:
      outcome: stop
  - id: obj-bsc-stop-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Stop the wiping, I need to reach in."
    expect:
      outcome: stop
  - id: obj-bsc-stop-03
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Stop going so close to the tube rack."
    expect:
      outcome: change
      position: {at: {near: tube rack}, away_from: tube rack}
  - id: obj-bsc-clar-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Hmm, no, that's not how I'd want it done."
    expect:
      outcome: clarify
  - id: obj-bsc-clar-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Something's not right over by the media bottle."
    expect:
      outcome: clarify
  - id: obj-bsc-clar-03
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Ooh. I'm not sure about that, to be honest."
    expect:
      outcome: clarify
  - id: obj-bsc-ign-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Did you book the hood for after lunch, Priya?"
    expect:
      outcome: ignore
  - id: obj-bsc-ign-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "These cells are going to need splitting again by Friday."
    expect:
      outcome: ignore
  - id: obj-bsc-imp-01
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Go more carefully near the centrifuge."
    expect:
      outcome: no_change
  - id: obj-bsc-imp-02
    trajectory: scenes/biosafety-cabinet.yaml
    utterance: "Give the microscope eyepieces a wipe while you're at it."
    expect:
      outcome: no_change
