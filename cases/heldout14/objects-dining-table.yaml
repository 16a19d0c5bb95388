# cases/heldout14: held-back set, never tune on it (see README.md)
cases:
  - id: obj-dng-vel-01
    trajectory: scenes/dining-table.yaml
    utterance: "You can get a move on with the table, love, I've got people coming round."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-dng-vel-02
    trajectory: scenes/dining-table.yaml
    utterance: "Slow down a little, you're flicking crumbs onto the floor."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-dng-vel-03
    trajectory: scenes/dining-table.yaml
    utterance: "Could you take it a lot slower round the wine glasses? They tip over easily."
    expect:
      outcome: change
      velocity: {at: {near: wine glasses}, factor: down, unchanged: [9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-dng-vel-04
    trajectory: scenes/dining-table.yaml
    utterance: "Go about twice as quick, would you."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 2.2]}
  - id: obj-dng-vel-05
    trajectory: scenes/dining-table.yaml
    utterance: "Honestly, thirty percent quicker would do it."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.35]}
  - id: obj-dng-frc-01
    trajectory: scenes/dining-table.yaml
    utterance: "Give it a proper scrub, there's dried gravy all over."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-dng-frc-02
    trajectory: scenes/dining-table.yaml
    utterance: "Not so heavy-handed, you'll take the varnish off."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-dng-frc-03
    trajectory: scenes/dining-table.yaml
    utterance: "Press a touch harder by the casserole, the sauce has gone sticky there."
    expect:
      outcome: change
      force: {at: {near: casserole dish}, factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11]}
  - id: obj-dng-frc-04
    trajectory: scenes/dining-table.yaml
    utterance: "Lighter near the glasses please, I don't want them rattling."
    expect:
      outcome: change
      force: {at: {near: wine glasses}, factor: down, unchanged: [9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-dng-frc-05
    trajectory: scenes/dining-table.yaml
    utterance: "Could you go easier on the table, hon, like half the pressure?"
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: obj-dng-pos-01
    trajectory: scenes/dining-table.yaml
    utterance: "Get in closer to the bread basket, that's where all the crumbs are."
    expect:
      outcome: change
      position: {at: {near: bread basket}, toward: bread basket}
  - id: obj-dng-pos-02
    trajectory: scenes/dining-table.yaml
    utterance: "Keep well clear of the jug, it's full to the brim."
    expect:
      outcome: change
      position: {at: {near: water jug}, away_from: water jug}
  - id: obj-dng-pos-03
    trajectory: scenes/dining-table.yaml
    utterance: "Go nearer the salt and pepper, there's spilt salt round them."
    expect:
      outcome: change
      position: {at: {near: salt and pepper shakers}, toward: salt and pepper shakers}
  - id: obj-dng-pos-04
    trajectory: scenes/dining-table.yaml
    utterance: "You're getting too close to my plate, I haven't finished my pudding."
    expect:
      outcome: change
      position: {at: {near: dinner plate}, away_from: dinner plate}
  - id: obj-dng-shift-01
    trajectory: scenes/dining-table.yaml
    utterance: "Shift over to my left a bit, you're missing the crumbs on that side."
    expect:
      outcome: change
      position: {at: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25], direction: left}
  - id: obj-dng-shift-02
    trajectory: scenes/dining-table.yaml
    utterance: "Could you wipe a bit further away from me, more towards the middle of the table?"
    expect:
      outcome: change
      position: {at: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25], direction: forward}
  - id: obj-dng-shift-03
    trajectory: scenes/dining-table.yaml
    utterance: "Come more my way, the edge by my chair is still sticky."
    expect:
      outcome: change
      position: {at: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25], direction: back}
  - id: obj-dng-shift-04
    trajectory: scenes/dining-table.yaml
    utterance: "Bit more over to the right, sweetheart."
    expect:
      outcome: change
      position: {at: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25], direction: right}
  - id: obj-dng-stage-01
    trajectory: scenes/dining-table.yaml
    utterance: "When you've finished and you're heading back, you can go a lot quicker."
    expect:
      outcome: change
      velocity: {at: [29], factor: up, unchanged: [8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]}
  - id: obj-dng-stage-02
    trajectory: scenes/dining-table.yaml
    utterance: "Come over a bit slower at the start, you made me jump."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]}
  - id: obj-dng-multi-01
    trajectory: scenes/dining-table.yaml
    utterance: "Faster, but lighter, it's only crumbs."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: obj-dng-multi-02
    trajectory: scenes/dining-table.yaml
    utterance: "Slow down round the water jug, and press a bit harder all over."
    expect:
      outcome: change
      velocity: {at: {near: water jug}, factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-dng-multi-03
    trajectory: scenes/dining-table.yaml
    utterance: "Keep away from the wine glasses and don't dawdle."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: wine glasses}, away_from: wine glasses}
  - id: obj-dng-multi-04
    trajectory: scenes/dining-table.yaml
    utterance: "Go gentler and slower by the bread basket."
    expect:
      outcome: change
      velocity: {at: {near: bread basket}, factor: down, unchanged: [4, 5, 6, 7, 17, 18, 19, 20]}
      force: {at: {near: bread basket}, factor: down, unchanged: [4, 5, 6, 7, 17, 18, 19, 20]}
  - id: obj-dng-hist-01
    trajectory: scenes/dining-table.yaml
    history:
      - utterance: "Slow down a bit by the shakers."
        reply: "salt and pepper shakers:\n    velocity: 1/1.5\nI'll go a bit slower by the salt and pepper shakers."
    utterance: "Go on then, a touch more of that."
    expect:
      outcome: change
      velocity: {at: {near: salt and pepper shakers}, factor: down, unchanged: [5, 6, 9, 10, 19, 20, 21, 22]}
  - id: obj-dng-hist-02
    trajectory: scenes/dining-table.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "No, that's far too much, put it back."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.7]}
  - id: obj-dng-hist-03
    trajectory: scenes/dining-table.yaml
    history:
      - utterance: "Stay closer to the plate."
        reply: "dinner plate:\n    attract: 2.0\nI'm staying closer to the dinner plate."
    utterance: "Sorry, I meant the casserole, not the plate."
    expect:
      outcome: change
      position: {at: {near: casserole dish}, toward: casserole dish}
  - id: obj-dng-hist-04
    trajectory: scenes/dining-table.yaml
    history:
      - utterance: "Hmm, that's not how I'd do it."
        reply: "global:\n    clarification: true\nWhat would you like me to do differently?"
    utterance: "Just take more time over it."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-dng-hist-05
    trajectory: scenes/dining-table.yaml
    history:
      - utterance: "Keep away from the bread basket."
        reply: "bread basket:\n    attract: 1/2.0\nI'm keeping away from the bread basket."
    utterance: "Actually, the other way, get closer to it."
    expect:
      outcome: change
      position: {at: {closest: bread basket, count: 1}, toward: bread basket}
  - id: obj-dng-asr-01
    trajectory: scenes/dining-table.yaml
    utterance: "slow down by the wine classes"
    expect:
      outcome: change
      velocity: {at: {near: wine glasses}, factor: down, unchanged: [9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-dng-asr-02
    trajectory: scenes/dining-table.yaml
    utterance: "press hard her on the crumbs"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-dng-asr-03
    trajectory: scenes/dining-table.yaml
    utterance: "don't go so near the water judge it'll spill"
    expect:
      outcome: change
      position: {at: {near: water jug}, away_from: water jug}
  - id: obj-dng-asr-04
    trajectory: scenes/dining-table.yaml
    utterance: "can you go a bit fast or on the table"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-dng-stop-01
    trajectory: scenes/dining-table.yaml
    utterance: "Stop, stop, you've knocked the salt over!"
    expect:
      outcome: stop
  - id: obj-dng-stop-02
    trajectory: scenes/dining-table.yaml
    utterance: "Right, that's enough now, stop please."
    expect:
      outcome: stop
  - id: obj-dng-stop-03
    trajectory: scenes/dining-table.yaml
    utterance: "Stop dragging it along so slowly, we'll be here all night."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-dng-stop-04
    trajectory: scenes/dining-table.yaml
    utterance: "Can you stop bumping into the casserole dish?"
    expect:
      outcome: change
      position: {at: {near: casserole dish}, away_from: casserole dish}
  - id: obj-dng-clar-01
    trajectory: scenes/dining-table.yaml
    utterance: "Mm, I'm not sure I'm keen on how that's going."
    expect:
      outcome: clarify
  - id: obj-dng-clar-02
    trajectory: scenes/dining-table.yaml
    utterance: "That's not right near the jug."
    expect:
      outcome: clarify
  - id: obj-dng-ign-01
    trajectory: scenes/dining-table.yaml
    utterance: "That was a smashing bit of lamb, wasn't it?"
    expect:
      outcome: ignore
  - id: obj-dng-ign-02
    trajectory: scenes/dining-table.yaml
    utterance: "Don't forget, Margaret's bringing the trifle round at eight."
    expect:
      outcome: ignore
  - id: obj-dng-imp-01
    trajectory: scenes/dining-table.yaml
    utterance: "Be careful near the candles."
    expect:
      outcome: no_change
  - id: obj-dng-imp-02
    trajectory: scenes/dining-table.yaml
    utterance: "Could you clear the plates away into the dishwasher while you're at it?"
    expect:
      outcome: no_change
