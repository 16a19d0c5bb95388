# cases/heldout53: held-back set, never tune on it (see README.md)
name: forehead-cool-compress
description: Lay a cool gel compress on the forehead of a person reclined in an armchair, sweep it gently out to each temple and back twice, then lift it away.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
landmarks:
  forehead: [0.72, 0.0, 1.28]
  hairline: [0.74, 0.0, 1.34]
  left temple: [0.74, -0.07, 1.27]
  right temple: [0.74, 0.07, 1.27]
  left eye: [0.70, -0.035, 1.22]
  right eye: [0.70, 0.035, 1.22]
  nose: [0.67, 0.0, 1.19]
waypoints:
  - {x: [0.40, 0.0, 1.40], v: 0.04, f: 0.0}
  - {x: [0.61, 0.0, 1.30], v: 0.04, f: 0.0}
  - {x: [0.705, 0.0, 1.285], v: 0.02, f: 1.5}
  - {x: [0.725, 0.06, 1.275], v: 0.02, f: 1.5}
  - {x: [0.705, 0.0, 1.285], v: 0.02, f: 1.5}
  - {x: [0.725, -0.06, 1.275], v: 0.02, f: 1.5}
  - {x: [0.705, 0.0, 1.285], v: 0.02, f: 1.5}
  - {x: [0.725, 0.06, 1.275], v: 0.02, f: 1.5}
  - {x: [0.705, 0.0, 1.285], v: 0.02, f: 1.5}
  - {x: [0.725, -0.06, 1.275], v: 0.02, f: 1.5}
  - {x: [0.705, 0.0, 1.285], v: 0.02, f: 1.5}
  - {x: [0.61, 0.0, 1.32], v: 0.04, f: 0.0}
  - {x: [0.40, 0.0, 1.40], v: 0.04, f: 0.0}
