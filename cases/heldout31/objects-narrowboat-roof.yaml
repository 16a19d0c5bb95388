# cases/heldout31: held-back set, never tune on it (see README.md)
# Scene: scenes/narrowboat-roof.yaml (frame turned 35 degrees). Contact waypoints 3-27,
# approach 1-2, retreat 28-29.
cases:
  # --- speed -------------------------------------------------------------------------------
  - id: obj-nbr-vel-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Crikey, you're taking your time up there. Can you get a move on?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-nbr-vel-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Ease off the speed just a little, it's flicking water all over the towpath."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-nbr-vel-03
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Go steady round the plant pots, I don't want my herbs knocked over."
    expect:
      outcome: change
      velocity: {at: {near: plant pots}, factor: down, unchanged: {near: chimney}}
  - id: obj-nbr-vel-04
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "You can whizz past the chimney a bit quicker, there's hardly any muck there."
    expect:
      outcome: change
      velocity: {at: {near: chimney}, factor: up, unchanged: {near: plant pots}}
  # --- force -------------------------------------------------------------------------------
  - id: obj-nbr-frc-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Put a bit more elbow grease into it, the ducks have made a right mess."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-nbr-frc-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Not so heavy near the solar panel, the glass on it scratches easily."
    expect:
      outcome: change
      force: {at: {near: solar panel}, factor: down, unchanged: {near: plant pots}}
  - id: obj-nbr-frc-03
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Really scrub hard around the mooring rope, that's where all the green stuff grows."
    expect:
      outcome: change
      force: {at: {near: mooring rope}, factor: up, unchanged: {near: plant pots}}
  # --- position ----------------------------------------------------------------------------
  - id: obj-nbr-pos-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Get in closer to the watering can, you're leaving a dirty strip next to it."
    expect:
      outcome: change
      position: {at: {near: watering can}, toward: watering can}
  - id: obj-nbr-pos-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Keep well clear of the chimney, it's still hot from the stove last night."
    expect:
      outcome: change
      position: {at: {near: chimney}, away_from: chimney}
  - id: obj-nbr-pos-03
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Shift the whole thing a smidge to the left, would you?"
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-nbr-pos-04
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Reach a bit further forward, you're not getting anywhere near the far edge."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-nbr-pos-05
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Don't crowd the life ring so much, give it a bit of room."
    expect:
      outcome: change
      position: {at: {near: life ring}, away_from: life ring}
  - id: obj-nbr-pos-06
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Bring it all back towards me a touch, nearer the towpath side."
    expect:
      outcome: change
      position: {at: all, direction: back}
  # --- stage -------------------------------------------------------------------------------
  - id: obj-nbr-stage-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Once you've finished and you're heading back, you can put your foot down."
    expect:
      outcome: change
      velocity: {at: [28, 29], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]}
  - id: obj-nbr-stage-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "On the way in, before you start scrubbing, take it slower."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]}
  # --- multi -------------------------------------------------------------------------------
  - id: obj-nbr-multi-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Slower and a bit gentler all round, it's an old paint job on that roof."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.55, 0.95]}
  - id: obj-nbr-multi-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Go quicker in general, but press lighter around the pots."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: plant pots}, factor: down, unchanged: {near: chimney}}
  - id: obj-nbr-multi-03
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Keep off the solar panel, and push harder everywhere else."
    expect:
      outcome: change
      position: {at: {near: solar panel}, away_from: solar panel}
      force: {at: {near: plant pots}, factor: up}
  # --- history -----------------------------------------------------------------------------
  - id: obj-nbr-hist-01
    trajectory: scenes/narrowboat-roof.yaml
    history:
      - utterance: "Go a bit slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Mm, bit more of that, just a touch."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-nbr-hist-02
    trajectory: scenes/narrowboat-roof.yaml
    history:
      - utterance: "Press harder on the roof."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Actually no, put it back how it was before."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.6]}
  - id: obj-nbr-hist-03
    trajectory: scenes/narrowboat-roof.yaml
    history:
      - utterance: "Slow down by the watering can."
        reply: "watering can:\n    velocity: 1/2.0\nI'll slow down near the watering can."
    utterance: "Sorry, I got muddled, I meant the plant pots, not the can."
    expect:
      outcome: change
      velocity: {at: {near: plant pots}, factor: down}
  - id: obj-nbr-hist-04
    trajectory: scenes/narrowboat-roof.yaml
    history:
      - utterance: "Something's off round the life ring."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the life ring?"
    utterance: "Just don't go so near it."
    expect:
      outcome: change
      position: {at: {near: life ring}, away_from: life ring}
  # --- speech-recognition damage -----------------------------------------------------------
  - id: obj-nbr-asr-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "slow her near the plan pots"
    expect:
      outcome: change
      velocity: {at: {near: plant pots}, factor: down, unchanged: {near: chimney}}
  - id: obj-nbr-asr-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "go fast or over the solo panel"
    expect:
      outcome: change
      velocity: {at: {near: solar panel}, factor: up, unchanged: {near: plant pots}}
  - id: obj-nbr-asr-03
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "can you keep a way from the chim knee"
    expect:
      outcome: change
      position: {at: {near: chimney}, away_from: chimney}
  - id: obj-nbr-asr-04
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "press hard are by the morning rope"
    expect:
      outcome: change
      force: {at: {near: mooring rope}, factor: up, unchanged: {near: plant pots}}
  # --- stops -------------------------------------------------------------------------------
  - id: obj-nbr-stop-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Stop! There's a boat coming through the lock."
    expect:
      outcome: stop
  - id: obj-nbr-stop-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Okay, please stop now, that'll do for today."
    expect:
      outcome: stop
  - id: obj-nbr-stop-03
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Stop scrubbing so hard on the solar panel."
    expect:
      outcome: change
      force: {at: {near: solar panel}, factor: down, unchanged: {near: plant pots}}
  # --- clarify -----------------------------------------------------------------------------
  - id: obj-nbr-clar-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Hmm, I'm not keen on the way it's going now."
    expect:
      outcome: clarify
  - id: obj-nbr-clar-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "That's not what I had in mind by the watering can."
    expect:
      outcome: clarify
  - id: obj-nbr-clar-03
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Ooh, no, no, not like that."
    expect:
      outcome: clarify
  # --- ignore ------------------------------------------------------------------------------
  - id: obj-nbr-ign-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Lovely morning for it, isn't it? The herons are out."
    expect:
      outcome: ignore
  - id: obj-nbr-ign-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "I'll just nip inside and put the kettle on."
    expect:
      outcome: ignore
  # --- impossible --------------------------------------------------------------------------
  - id: obj-nbr-imp-01
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Give the tiller a wipe while you're at it."
    expect:
      outcome: no_change
  - id: obj-nbr-imp-02
    trajectory: scenes/narrowboat-roof.yaml
    utterance: "Steer clear of the bicycle, it's chained to the rail."
    expect:
      outcome: no_change
