# cases/heldout46: held-back set, never tune on it (see README.md)
# Scene: a robot wiping down an aircraft galley worktop between services (frame turned 40 deg).
# Contact waypoints 3-29; approach 1-2; retreat 30-31 (29 is contact after the last labelled one).
cases:
  # --- speed -------------------------------------------------------------------------------
  - id: obj-gly-vel-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Could you go about thirty percent quicker? We're starting our descent soon."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.36]}
  - id: obj-gly-vel-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Ease off the speed a touch, you're flicking crumbs all over the floor."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-gly-vel-03
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Slow right down round the coffee maker, the jug's still hot."
    expect:
      outcome: change
      velocity: {at: {near: coffee maker}, factor: down, unchanged: {near: ice drawer}}
  - id: obj-gly-vel-04
    trajectory: scenes/aircraft-galley.yaml
    utterance: "You can whizz along by the ice drawer, there's nothing there to knock over."
    expect:
      outcome: change
      velocity: {at: {near: ice drawer}, factor: up, unchanged: {near: waste flap}}
  # --- force -------------------------------------------------------------------------------
  - id: obj-gly-frc-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "There's dried-on coffee all over this, really get stuck in and scrub."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-gly-frc-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Lighter near the paper cups or you'll squash the whole stack."
    expect:
      outcome: change
      force: {at: {near: paper cups}, factor: down, unchanged: {near: ice drawer}}
  - id: obj-gly-frc-03
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Press a wee bit harder by the sugar sachets, somebody's spilt juice there and it's tacky."
    expect:
      outcome: change
      force: {at: {near: sugar sachets}, factor: up, unchanged: {near: coffee maker}}
  # --- position ----------------------------------------------------------------------------
  - id: obj-gly-pos-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Don't go so close to the coffee maker, the drip tray's full to the brim."
    expect:
      outcome: change
      position: {at: {near: coffee maker}, away_from: coffee maker}
  - id: obj-gly-pos-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Get right in towards the hot water tap, there's limescale all round the bottom of it."
    expect:
      outcome: change
      position: {at: {near: hot water tap}, toward: hot water tap}
  - id: obj-gly-pos-03
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Shift the whole lot over to the left by a couple of centimetres."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: left}
  - id: obj-gly-pos-04
    trajectory: scenes/aircraft-galley.yaml
    utterance: "You keep missing the strip along the edge nearest me, come a bit more this way."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: back}
  - id: obj-gly-pos-05
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Can you reach a little further forward? There's a smear right up against the wall."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: forward}
  - id: obj-gly-pos-06
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Keep well clear of the waste flap, it jams open if you so much as nudge it."
    expect:
      outcome: change
      position: {at: {near: waste flap}, away_from: waste flap}
  # --- stage -------------------------------------------------------------------------------
  - id: obj-gly-stage-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Once you've done the worktop and you're heading back to your start spot, go double speed."
    expect:
      outcome: change
      velocity: {at: [30, 31], factor: [1.9, 2.1], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27]}
  - id: obj-gly-stage-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "When you first swing in over the counter, take it slower, there's folk in the aisle."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27]}
  # --- several changes ---------------------------------------------------------------------
  - id: obj-gly-multi-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Faster overall, but press more lightly round the paper cups."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: paper cups}, factor: down, unchanged: {near: ice drawer}}
  - id: obj-gly-multi-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Half the speed and twice the pressure, this worktop is absolutely filthy."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
      force: {at: all, factor: [1.9, 2.1]}
  - id: obj-gly-multi-03
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Not so near the ice drawer, and pick up the pace a little while you're at it."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.7]}
      position: {at: {near: ice drawer}, away_from: ice drawer}
  # --- history -----------------------------------------------------------------------------
  - id: obj-gly-hist-01
    trajectory: scenes/aircraft-galley.yaml
    history:
      - utterance: "Go a bit slower, please."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Go on, a touch more than that, pet."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.95]}
  - id: obj-gly-hist-02
    trajectory: scenes/aircraft-galley.yaml
    history:
      - utterance: "Press harder around the hot water tap."
        reply: "hot water tap:\n    force: 2.0\nI'm pressing harder around the hot water tap."
    utterance: "Actually, scrap that, it was fine how it was."
    expect:
      outcome: change
      force: {at: {near: hot water tap}, factor: down, unchanged: {near: waste flap}}
  - id: obj-gly-hist-03
    trajectory: scenes/aircraft-galley.yaml
    history:
      - utterance: "Keep away from the coffee maker."
        reply: "coffee maker:\n    attract: 1/2.0\nI'm keeping away from the coffee maker."
    utterance: "Even further, you're still catching the power lead."
    expect:
      outcome: change
      position: {at: {closest: coffee maker, count: 2}, away_from: coffee maker}
  - id: obj-gly-hist-04
    trajectory: scenes/aircraft-galley.yaml
    history:
      - utterance: "Ugh, that's not right at all."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "The speed. It's crawling, and we've got a trolley to load."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  # --- speech-recognition damage -----------------------------------------------------------
  - id: obj-gly-asr-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "go fast or past the ice draw"
    expect:
      outcome: change
      velocity: {at: {near: ice drawer}, factor: up, unchanged: {near: waste flap}}
  - id: obj-gly-asr-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "less pressure by the coffee make her"
    expect:
      outcome: change
      force: {at: {near: coffee maker}, factor: down, unchanged: {near: sugar sachets}}
  - id: obj-gly-asr-03
    trajectory: scenes/aircraft-galley.yaml
    utterance: "keep away from the sugar sashays"
    expect:
      outcome: change
      position: {at: {near: sugar sachets}, away_from: sugar sachets}
  - id: obj-gly-asr-04
    trajectory: scenes/aircraft-galley.yaml
    utterance: "press hard are on the hole counter"
    expect:
      outcome: change
      force: {at: all, factor: up}
  # --- stops and not-stops -----------------------------------------------------------------
  - id: obj-gly-stop-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Stop, stop, there's a passenger coming through!"
    expect:
      outcome: stop
  - id: obj-gly-stop-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Okay, stop now please, the seatbelt sign's just come on."
    expect:
      outcome: stop
  - id: obj-gly-stop-03
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Stop dawdling round the hot water tap, it only needs a quick once-over."
    expect:
      outcome: change
      velocity: {at: {near: hot water tap}, factor: up, unchanged: {near: waste flap}}
  # --- unclear -----------------------------------------------------------------------------
  - id: obj-gly-clar-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Mm, no, that's not it, not like that at all."
    expect:
      outcome: clarify
  - id: obj-gly-clar-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "That looks a bit off near the coffee maker."
    expect:
      outcome: clarify
  - id: obj-gly-clar-03
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Honestly, that's not how we do it on this airline."
    expect:
      outcome: clarify
  # --- not for the robot -------------------------------------------------------------------
  - id: obj-gly-ign-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Has anybody seen where I put the duty-free forms?"
    expect:
      outcome: ignore
  - id: obj-gly-ign-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Tea's brewed, Sandra, do you want a biscuit with it?"
    expect:
      outcome: ignore
  # --- objects that are not in the scene ---------------------------------------------------
  - id: obj-gly-imp-01
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Slow down when you go past the ovens."
    expect:
      outcome: no_change
  - id: obj-gly-imp-02
    trajectory: scenes/aircraft-galley.yaml
    utterance: "Give the trolley handles a good hard scrub as well."
    expect:
      outcome: no_change
