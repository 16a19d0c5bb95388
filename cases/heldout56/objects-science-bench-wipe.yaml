# cases/heldout56: held-back set, never tune on it (see README.md)

cases:
  - id: obj-sci-vel-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Could you speed up a bit? The bell goes in ten minutes."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: obj-sci-vel-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "You're dawdling, get a move on, I've got a class coming in."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: obj-sci-vel-03
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Take it really slowly round the microscope, it's the expensive one."
    expect: {outcome: change, velocity: {at: {near: microscope}, factor: down, unchanged: {near: "test tube rack"}}}
  - id: obj-sci-vel-04
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Halve your speed over this bench, would you."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - id: obj-sci-frc-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "That's barely touching the surface, give it some proper elbow grease."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: obj-sci-frc-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Ease off the pressure a little near the goggles, the lenses scratch easily."
    expect: {outcome: change, force: {at: {near: "safety goggles"}, factor: [0.55, 0.97], unchanged: {near: microscope}}}
  - id: obj-sci-frc-03
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Press much harder, there's dried-on copper sulphate all over this bench."
    expect: {outcome: change, force: {at: all, factor: [1.8, 3.0]}}
  - id: obj-sci-pos-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Get in closer round the base of the burner, there's gunk there."
    expect: {outcome: change, position: {at: {near: "bunsen burner"}, toward: "bunsen burner"}}
  - id: obj-sci-pos-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Keep well clear of the test tubes, they'll tip over."
    expect: {outcome: change, position: {at: {near: "test tube rack"}, away_from: "test tube rack"}}
  - id: obj-sci-pos-03
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Can you come over to the left a little?"
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: obj-sci-pos-04
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Reach further forward, you're missing the strip along the back."
    expect: {outcome: change, position: {at: all, direction: forward}}
  - id: obj-sci-pos-05
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "You're reaching too far, come back a bit."
    expect: {outcome: change, position: {at: all, direction: back}}
  - id: obj-sci-pos-06
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Raise it all up by a couple of centimetres, would you?"
    expect: {outcome: change, position: {at: all, direction: up}}
  - id: obj-sci-stage-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "When you're heading back to your resting spot, you can speed up."
    expect: {outcome: change, velocity: {at: [19], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}}
  - id: obj-sci-stage-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Slow down on the way in, before you touch the bench."
    expect: {outcome: change, velocity: {at: [2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}}
  - id: obj-sci-multi-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Go slower and press a bit harder."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: [1.05, 1.6]}}
  - id: obj-sci-multi-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Lighter around the microscope, but you can whizz through the rest."
    expect: {outcome: change, force: {at: {near: microscope}, factor: down, unchanged: {near: "test tube rack"}}, velocity: {at: [7, 10, 13, 15, 17], factor: up}}
  - id: obj-sci-multi-03
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Move a bit further away from the gas tap and slow right down there."
    expect: {outcome: change, position: {at: {near: "gas tap"}, away_from: "gas tap"}, velocity: {at: {near: "gas tap"}, factor: down, unchanged: {near: "test tube rack"}}}
  - id: obj-sci-hist-01
    trajectory: scenes/science-bench-wipe.yaml
    history:
      - utterance: "Go a little slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Bit more, it's still rushing."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: obj-sci-hist-02
    trajectory: scenes/science-bench-wipe.yaml
    history:
      - utterance: "Press harder by the Bunsen burner."
        reply: "bunsen burner:\n    force: 2.0\nI'm pressing harder by the Bunsen burner."
    utterance: "Actually no, put that back how you had it, it was fine before."
    expect: {outcome: change, force: {at: {near: "bunsen burner"}, factor: down, unchanged: {near: microscope}}}
  - id: obj-sci-hist-03
    trajectory: scenes/science-bench-wipe.yaml
    history:
      - utterance: "Hmm, that's not quite it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's the speed, it's too fast for me to keep an eye on."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: obj-sci-hist-04
    trajectory: scenes/science-bench-wipe.yaml
    history:
      - utterance: "Closer to the exercise books, please."
        reply: "exercise books:\n    attract: 2.0\nI'm moving closer to the exercise books."
    utterance: "No, sorry, I meant the goggles."
    expect: {outcome: change, position: {at: {near: "safety goggles"}, toward: "safety goggles"}}
  - id: obj-sci-asr-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Slow down near the Benson burner."
    expect: {outcome: change, velocity: {at: {near: "bunsen burner"}, factor: down, unchanged: {near: microscope}}}
  - id: obj-sci-asr-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Go lighter by the micro scope its delicate"
    expect: {outcome: change, force: {at: {near: microscope}, factor: down, unchanged: {near: "test tube rack"}}}
  - id: obj-sci-asr-03
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "keep off the test tube wreck it's wobbly"
    expect: {outcome: change, position: {at: {near: "test tube rack"}, away_from: "test tube rack"}}
  - id: obj-sci-asr-04
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "press hard her round the gas tab"
    expect: {outcome: change, force: {at: {near: "gas tap"}, factor: up, unchanged: {near: "test tube rack"}}}
  - id: obj-sci-stop-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Stop! There's a broken slide under there."
    expect: {outcome: stop}
  - id: obj-sci-stop-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Okay, stop now please, I need to get the trays out."
    expect: {outcome: stop}
  - id: obj-sci-stop-03
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Stop crowding the gas tap, you'll knock it on."
    expect: {outcome: change, position: {at: {near: "gas tap"}, away_from: "gas tap"}}
  - id: obj-sci-clar-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Hmm, that doesn't look right to me, that's not how the technician does it."
    expect: {outcome: clarify}
  - id: obj-sci-clar-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Eh, no, that's wrong by the books."
    expect: {outcome: clarify}
  - id: obj-sci-clar-03
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Oh dear, I'm not keen on what you're doing."
    expect: {outcome: clarify}
  - id: obj-sci-ign-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Has anyone seen who left the magnesium ribbon out?"
    expect: {outcome: ignore}
  - id: obj-sci-ign-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Sorry, Mr Patel, I'll be with you in two ticks."
    expect: {outcome: ignore}
  - id: obj-sci-imp-01
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Be careful near the thermometer."
    expect: {outcome: no_change}
  - id: obj-sci-imp-02
    trajectory: scenes/science-bench-wipe.yaml
    utterance: "Put a bit more disinfectant on the cloth, would you?"
    expect: {outcome: no_change}
