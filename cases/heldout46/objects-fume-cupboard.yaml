# cases/heldout46: held-back set, never tune on it (see README.md)
# Scene: a robot wiping the base of a chemistry-lab fume cupboard in front-to-back strokes
# (frame turned 135 deg). Contact waypoints 3-27; approach 1-2; retreat 28-29.
cases:
  # --- speed -------------------------------------------------------------------------------
  - id: obj-fum-vel-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Go twice as slow, I want to see it actually lifting the residue."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: obj-fum-vel-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "You're going at a snail's pace, speed it up a lot."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: obj-fum-vel-03
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Nice and slow past the reagent bottles, please, some of those caps are loose."
    expect:
      outcome: change
      velocity: {at: {near: reagent bottles}, factor: down, unchanged: {near: digital balance}}
  - id: obj-fum-vel-04
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Around the retort stand you could afford to be a little quicker."
    expect:
      outcome: change
      velocity: {at: {near: retort stand}, factor: up, unchanged: {near: gas tap}}
  # --- force -------------------------------------------------------------------------------
  - id: obj-fum-frc-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Go easier on the pressure, this base is polypropylene and it scratches."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-fum-frc-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Put some elbow grease into it by the Bunsen burner, there's soot baked on."
    expect:
      outcome: change
      force: {at: {near: bunsen burner}, factor: up, unchanged: {near: digital balance}}
  - id: obj-fum-frc-03
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Reduce the force by a third."
    expect:
      outcome: change
      force: {at: all, factor: [0.62, 0.72]}
  # --- position ----------------------------------------------------------------------------
  - id: obj-fum-pos-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Give the retort stand a wider berth, the clamp arm sticks out."
    expect:
      outcome: change
      position: {at: {near: retort stand}, away_from: retort stand}
  - id: obj-fum-pos-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Go a bit closer to the digital balance, there's powder spilt round its feet."
    expect:
      outcome: change
      position: {at: {near: digital balance}, toward: digital balance}
  - id: obj-fum-pos-03
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Move over to the right slightly."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27], direction: right}
  - id: obj-fum-pos-04
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Hold the cloth a centimetre or so higher, would you."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27], direction: up}
  - id: obj-fum-pos-05
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Bring it in nearer the bunsen burner, you're missing the ring of soot."
    expect:
      outcome: change
      position: {at: {near: bunsen burner}, toward: bunsen burner}
  - id: obj-fum-pos-06
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Not so close to the waste beaker, it's half full of dilute acid."
    expect:
      outcome: change
      position: {at: {near: waste beaker}, away_from: waste beaker}
  # --- stage -------------------------------------------------------------------------------
  - id: obj-fum-stage-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Once you've finished and you're pulling back out of the cupboard, go quicker."
    expect:
      outcome: change
      velocity: {at: [28, 29], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]}
  - id: obj-fum-stage-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Slow and steady on the way in, mind the sash."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  # --- several changes ---------------------------------------------------------------------
  - id: obj-fum-multi-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Slower, and a lot gentler."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-fum-multi-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Steer clear of the reagent bottles, and scrub harder at the soot by the Bunsen."
    expect:
      outcome: change
      force: {at: {near: bunsen burner}, factor: up, unchanged: {near: digital balance}}
      position: {at: {near: reagent bottles}, away_from: reagent bottles}
  - id: obj-fum-multi-03
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Ease off the pressure near the gas tap and go faster by the digital balance."
    expect:
      outcome: change
      force: {at: {near: gas tap}, factor: down, unchanged: {near: digital balance}}
      velocity: {at: {near: digital balance}, factor: up, unchanged: {near: gas tap}}
  # --- history -----------------------------------------------------------------------------
  - id: obj-fum-hist-01
    trajectory: scenes/fume-cupboard.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Hmm, that's too much, meet me halfway."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.9]}
  - id: obj-fum-hist-02
    trajectory: scenes/fume-cupboard.yaml
    history:
      - utterance: "Go closer to the bunsen burner."
        reply: "bunsen burner:\n    attract: 2.0\nI'm moving closer to the Bunsen burner."
    utterance: "No, the other way, I meant away from it."
    expect:
      outcome: change
      position: {at: {closest: bunsen burner, count: 2}, away_from: bunsen burner}
  - id: obj-fum-hist-03
    trajectory: scenes/fume-cupboard.yaml
    history:
      - utterance: "Press harder near the retort stand."
        reply: "retort stand:\n    force: 2.0\nI'm pressing harder near the retort stand."
    utterance: "Sorry, I meant the gas tap, not the stand."
    expect:
      outcome: change
      force: {at: {near: gas tap}, factor: up}
  - id: obj-fum-hist-04
    trajectory: scenes/fume-cupboard.yaml
    history:
      - utterance: "Something's off with it by the waste beaker."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the waste beaker?"
    utterance: "It's pressing far too hard there."
    expect:
      outcome: change
      force: {at: {near: waste beaker}, factor: down, unchanged: {near: digital balance}}
  # --- speech-recognition damage -----------------------------------------------------------
  - id: obj-fum-asr-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "slower near the bun sen burner"
    expect:
      outcome: change
      velocity: {at: {near: bunsen burner}, factor: down, unchanged: {near: digital balance}}
  - id: obj-fum-asr-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "bit gentle are round the digital balance"
    expect:
      outcome: change
      force: {at: {near: digital balance}, factor: down, unchanged: {near: gas tap}}
  - id: obj-fum-asr-03
    trajectory: scenes/fume-cupboard.yaml
    utterance: "get in closer to the re agent bottles"
    expect:
      outcome: change
      position: {at: {near: reagent bottles}, toward: reagent bottles}
  - id: obj-fum-asr-04
    trajectory: scenes/fume-cupboard.yaml
    utterance: "can you do it a tad fast her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.7]}
  # --- stops and not-stops -----------------------------------------------------------------
  - id: obj-fum-stop-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Stop! The Bunsen's still lit!"
    expect:
      outcome: stop
  - id: obj-fum-stop-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Can you stop please, that's the fire alarm going off."
    expect:
      outcome: stop
  - id: obj-fum-stop-03
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Stop getting so close to the gas tap, you'll knock the lever on."
    expect:
      outcome: change
      position: {at: {near: gas tap}, away_from: gas tap}
  # --- unclear -----------------------------------------------------------------------------
  - id: obj-fum-clar-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "That's not quite what I was picturing, to be honest."
    expect:
      outcome: clarify
  - id: obj-fum-clar-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Hmm, it looks a bit wrong around the reagent bottles."
    expect:
      outcome: clarify
  - id: obj-fum-clar-03
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Ooh, I'm not so sure about that."
    expect:
      outcome: clarify
  # --- not for the robot -------------------------------------------------------------------
  - id: obj-fum-ign-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Has anyone booked the spectrometer for Thursday afternoon?"
    expect:
      outcome: ignore
  - id: obj-fum-ign-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "These goggles always steam up on me."
    expect:
      outcome: ignore
  # --- objects that are not in the scene ---------------------------------------------------
  - id: obj-fum-imp-01
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Slow down when you get to the sink."
    expect:
      outcome: no_change
  - id: obj-fum-imp-02
    trajectory: scenes/fume-cupboard.yaml
    utterance: "Press a bit harder on the hotplate."
    expect:
      outcome: no_change
