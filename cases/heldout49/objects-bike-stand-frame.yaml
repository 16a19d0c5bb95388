# cases/heldout49: held-back set, never tune on it (see README.md)
cases:
  - id: obj-bik-vel-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "You're dawdling a bit there, could you get a move on?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-bik-vel-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Could you do it at about half the speed you're going now?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: obj-bik-vel-03
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Ease off the pace a little round the bell, it rattles loose."
    expect:
      outcome: change
      velocity: {at: {near: bell}, factor: down, unchanged: {near: saddle}}
  - id: obj-bik-vel-04
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Blimey, that's far too slow, we've six more bikes to do today."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: obj-bik-frc-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Put your back into it a bit more, that's proper road muck."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-bik-frc-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Don't scrub the saddle so hard, it's real leather."
    expect:
      outcome: change
      force: {at: {near: saddle}, factor: down, unchanged: {near: brake lever}}
  - id: obj-bik-frc-03
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Lighter touch over the front light, the lens scratches easily."
    expect:
      outcome: change
      force: {at: {near: front light}, factor: down, unchanged: {near: saddle}}
  - id: obj-bik-pos-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Get in a bit closer to the bottle cage, there's mud caked behind it."
    expect:
      outcome: change
      position: {at: {near: water bottle cage}, toward: water bottle cage}
  - id: obj-bik-pos-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Keep your distance from the bell, I've only just fitted it."
    expect:
      outcome: change
      position: {at: {near: bell}, away_from: bell}
  - id: obj-bik-pos-03
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Give the brake levers a bit more room, the cables are loose."
    expect:
      outcome: change
      position: {at: {near: brake lever}, away_from: brake lever}
  - id: obj-bik-pos-04
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Shift over a touch to the left."
    expect:
      outcome: change
      position: {at: [6, 10, 13], direction: left}
  - id: obj-bik-pos-05
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Could you work a few centimetres higher up on the frame?"
    expect:
      outcome: change
      position: {at: [6, 10, 15], direction: up}
  - id: obj-bik-pos-06
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "The worst of the grime is lower down, so drop down a little."
    expect:
      outcome: change
      position: {at: [6, 10, 15], direction: down}
  - id: obj-bik-stage-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Come over to the bike a bit slower, you made me jump just then."
    expect:
      outcome: change
      velocity: {at: [2, 3], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-bik-stage-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Once you've finished wiping you can zip back to your spot a lot quicker."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: [1.8, 3.0], unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-bik-multi-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Slower and gentler round the bell, please."
    expect:
      outcome: change
      velocity: {at: {near: bell}, factor: down, unchanged: {near: pump}}
      force: {at: {near: bell}, factor: down, unchanged: {near: pump}}
  - id: obj-bik-multi-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Speed up a touch, but ease off on the pressure overall."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: all, factor: down}
  - id: obj-bik-multi-03
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Press harder on the saddle, and move a little to the right while you're at it."
    expect:
      outcome: change
      force: {at: {near: saddle}, factor: up, unchanged: {near: brake lever}}
      position: {at: [6, 10, 13], direction: right}
  - id: obj-bik-hist-01
    trajectory: scenes/bike-stand-frame.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Ooh, a wee bit more than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: obj-bik-hist-02
    trajectory: scenes/bike-stand-frame.yaml
    history:
      - utterance: "Press harder on the saddle."
        reply: "saddle:\n    force: 2.0\nI'm pressing harder on the saddle."
    utterance: "Actually, undo that, I'd forgotten it's leather."
    expect:
      outcome: change
      force: {at: {near: saddle}, factor: down, unchanged: {near: brake lever}}
  - id: obj-bik-hist-03
    trajectory: scenes/bike-stand-frame.yaml
    history:
      - utterance: "Slow down near the bell."
        reply: "bell:\n    velocity: 1/2.0\nI'm slowing down near the bell."
    utterance: "No no, I meant by the pump, not the bell."
    expect:
      outcome: change
      velocity: {at: {near: pump}, factor: down}
  - id: obj-bik-hist-04
    trajectory: scenes/bike-stand-frame.yaml
    history:
      - utterance: "Hmm, that water bottle cage."
        reply: "global:\n    clarification: true\nWhat would you like me to change around the water bottle cage?"
    utterance: "Just be a bit gentler with it, it's only plastic."
    expect:
      outcome: change
      force: {at: {near: water bottle cage}, factor: down, unchanged: {near: saddle}}
  - id: obj-bik-asr-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "slow down by the break lever"
    expect:
      outcome: change
      velocity: {at: {near: brake lever}, factor: down, unchanged: {near: saddle}}
  - id: obj-bik-asr-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "gentle or on the saddle please"
    expect:
      outcome: change
      force: {at: {near: saddle}, factor: down, unchanged: {near: bell}}
  - id: obj-bik-asr-03
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "keep a way from the front lights"
    expect:
      outcome: change
      position: {at: {near: front light}, away_from: front light}
  - id: obj-bik-asr-04
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "fast or past the bottle gauge"
    expect:
      outcome: change
      velocity: {at: {near: water bottle cage}, factor: up, unchanged: {near: brake lever}}
  - id: obj-bik-stop-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Stop, stop, my keys are hanging off the handlebar!"
    expect:
      outcome: stop
  - id: obj-bik-stop-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Right, I reckon that's clean enough, stop please."
    expect:
      outcome: stop
  - id: obj-bik-stop-03
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Stop going so close to the pump, it'll knock it out of the clips."
    expect:
      outcome: change
      position: {at: {near: pump}, away_from: pump}
  - id: obj-bik-clar-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Nah, that's not how we do it in this shop."
    expect:
      outcome: clarify
  - id: obj-bik-clar-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "That's not right at all round the pump."
    expect:
      outcome: clarify
  - id: obj-bik-clar-03
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Eh, I'm not sure about what you're doing by the brake lever."
    expect:
      outcome: clarify
  - id: obj-bik-ign-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "My grandson bought me this bike for my seventieth, you know."
    expect:
      outcome: ignore
  - id: obj-bik-ign-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Is it still chucking it down out there, Dave?"
    expect:
      outcome: ignore
  - id: obj-bik-imp-01
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Give the chain a drop of oil while you're down there."
    expect:
      outcome: no_change
  - id: obj-bik-imp-02
    trajectory: scenes/bike-stand-frame.yaml
    utterance: "Could you wipe the spokes on the back wheel as well?"
    expect:
      outcome: no_change
