# cases/heldout31: held-back set, never tune on it (see README.md)
# Scene: scenes/ward-overbed-table.yaml (frame turned 130 degrees). Contact waypoints 3-26,
# approach 1-2, retreat 27-28.
cases:
  # --- speed -------------------------------------------------------------------------------
  - id: obj-obt-vel-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Could you slow down a little bit, love? It makes me nervous."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-obt-vel-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Can you do it twice as quick? My visitors are due any minute."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: obj-obt-vel-03
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Go slower near my reading glasses, please."
    expect:
      outcome: change
      velocity: {at: {near: reading glasses}, factor: down, unchanged: {near: tissue box}}
  - id: obj-obt-vel-04
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "No need to dawdle by the tissue box."
    expect:
      outcome: change
      velocity: {at: {near: tissue box}, factor: up, unchanged: {near: water jug}}
  # --- force -------------------------------------------------------------------------------
  - id: obj-obt-frc-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "That's far too rough, it's only a table, not a dirty oven."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-obt-frc-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Give it a proper scrub where the jug sits, it always goes sticky there."
    expect:
      outcome: change
      force: {at: {near: water jug}, factor: up, unchanged: {near: tissue box}}
  - id: obj-obt-frc-03
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Lighter around the cards, they fall over if you knock the table."
    expect:
      outcome: change
      force: {at: {near: get well cards}, factor: down, unchanged: {near: tissue box}}
  # --- position ----------------------------------------------------------------------------
  - id: obj-obt-pos-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Please don't go so close to my glasses, they're my only pair."
    expect:
      outcome: change
      position: {at: {near: reading glasses}, away_from: reading glasses}
  - id: obj-obt-pos-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Get right up close to the plastic cup, I spilt my juice round it."
    expect:
      outcome: change
      position: {at: {near: plastic cup}, toward: plastic cup}
  - id: obj-obt-pos-03
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Can you budge over to the right a tad?"
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-obt-pos-04
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Wipe a bit further back, nearer my end of the table."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: obj-obt-pos-05
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Keep your distance from the call button, I don't want to set it off by mistake."
    expect:
      outcome: change
      position: {at: {near: call button}, away_from: call button}
  - id: obj-obt-pos-06
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "You're missing the bit right by the tissues, go in closer there."
    expect:
      outcome: change
      position: {at: {near: tissue box}, toward: tissue box}
  # --- stage -------------------------------------------------------------------------------
  - id: obj-obt-stage-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "When you've done and you're pulling away, you can go quicker."
    expect:
      outcome: change
      velocity: {at: [27, 28], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  - id: obj-obt-stage-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Slow down as you're coming towards me at the beginning, it gives me a fright."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  # --- multi -------------------------------------------------------------------------------
  - id: obj-obt-multi-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Faster, and a good bit firmer too, it's been left filthy."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: [1.3, 3.0]}
  - id: obj-obt-multi-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Slow down by the water jug and don't press so hard by the glasses."
    expect:
      outcome: change
      velocity: {at: {near: water jug}, factor: down, unchanged: {near: tissue box}}
      force: {at: {near: reading glasses}, factor: down, unchanged: {near: tissue box}}
  - id: obj-obt-multi-03
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Go round the call button more widely, and a touch slower overall."
    expect:
      outcome: change
      position: {at: {near: call button}, away_from: call button}
      velocity: {at: all, factor: [0.6, 0.95]}
  # --- history -----------------------------------------------------------------------------
  - id: obj-obt-hist-01
    trajectory: scenes/ward-overbed-table.yaml
    history:
      - utterance: "Be gentler, please."
        reply: "global:\n    force: 1/2.0\nI'll be gentler."
    utterance: "Still a bit much for me, to be honest."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-obt-hist-02
    trajectory: scenes/ward-overbed-table.yaml
    history:
      - utterance: "Move it left a bit."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "Whoops, the other way, sorry."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-obt-hist-03
    trajectory: scenes/ward-overbed-table.yaml
    history:
      - utterance: "Faster near the cards."
        reply: "get well cards:\n    velocity: 2.0\nI'll go faster near the cards."
    utterance: "And the same by the cup."
    expect:
      outcome: change
      velocity: {at: {near: plastic cup}, factor: up}
  - id: obj-obt-hist-04
    trajectory: scenes/ward-overbed-table.yaml
    history:
      - utterance: "Hmm, that's a bit odd by the jug."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the water jug?"
    utterance: "Go a bit slower there, then."
    expect:
      outcome: change
      velocity: {at: {near: water jug}, factor: down, unchanged: {near: tissue box}}
  # --- speech-recognition damage -----------------------------------------------------------
  - id: obj-obt-asr-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "be more jen tell with the water judge"
    expect:
      outcome: change
      force: {at: {near: water jug}, factor: down, unchanged: {near: tissue box}}
  - id: obj-obt-asr-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "keep away from my reading classes"
    expect:
      outcome: change
      position: {at: {near: reading glasses}, away_from: reading glasses}
  - id: obj-obt-asr-03
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "slow down by the get well cars"
    expect:
      outcome: change
      velocity: {at: {near: get well cards}, factor: down, unchanged: {near: water jug}}
  - id: obj-obt-asr-04
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "go fast a near the issue box"
    expect:
      outcome: change
      velocity: {at: {near: tissue box}, factor: up, unchanged: {near: water jug}}
  # --- stops -------------------------------------------------------------------------------
  - id: obj-obt-stop-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Stop, stop, the nurse needs to get in here."
    expect:
      outcome: stop
  - id: obj-obt-stop-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Can you stop please, I'm feeling a bit queasy."
    expect:
      outcome: stop
  - id: obj-obt-stop-03
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Stop rushing around the jug like that."
    expect:
      outcome: change
      velocity: {at: {near: water jug}, factor: down, unchanged: {near: tissue box}}
  # --- clarify -----------------------------------------------------------------------------
  - id: obj-obt-clar-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Ooh, I don't like the look of what you're doing."
    expect:
      outcome: clarify
  - id: obj-obt-clar-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Something's not right with how you're doing it round the cup."
    expect:
      outcome: clarify
  - id: obj-obt-clar-03
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Mm, I'm not sure about that, dear."
    expect:
      outcome: clarify
  # --- ignore ------------------------------------------------------------------------------
  - id: obj-obt-ign-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "The food on this ward is dreadful, you know."
    expect:
      outcome: ignore
  - id: obj-obt-ign-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "My grandson drew that card on the end, isn't it sweet?"
    expect:
      outcome: no_change
  # --- impossible --------------------------------------------------------------------------
  - id: obj-obt-imp-01
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Wipe round the fruit bowl as well while you're there."
    expect:
      outcome: no_change
  - id: obj-obt-imp-02
    trajectory: scenes/ward-overbed-table.yaml
    utterance: "Go slower by the vase of flowers."
    expect:
      outcome: no_change
