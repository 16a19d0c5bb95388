# cases/heldout7: held-back set, never tune on it (see README.md)
name: knee-cream
description: Rub cream along the right leg of a seated person, from the knee up the thigh and back, three times.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right knee: [0.20, 0.15, 0.50]
  right thigh: [0.44, 0.15, 0.53]
  right hip: [0.66, 0.15, 0.56]
  right ankle: [0.18, 0.15, 0.10]
  left knee: [0.20, -0.15, 0.50]
  left thigh: [0.44, -0.15, 0.53]
  left hip: [0.66, -0.15, 0.56]
  left ankle: [0.18, -0.15, 0.10]
waypoints:
  - {x: [0.10, 0.15, 0.85], v: 0.04, f: 0.0}
  - {x: [0.20, 0.15, 0.66], v: 0.04, f: 0.0}
  - {x: [0.20, 0.15, 0.53], v: 0.03, f: 3.0}
  - {x: [0.44, 0.15, 0.56], v: 0.03, f: 3.0}
  - {x: [0.20, 0.15, 0.53], v: 0.03, f: 3.0}
  - {x: [0.44, 0.15, 0.56], v: 0.03, f: 3.0}
  - {x: [0.20, 0.15, 0.53], v: 0.03, f: 3.0}
  - {x: [0.44, 0.15, 0.56], v: 0.03, f: 3.0}
  - {x: [0.44, 0.15, 0.71], v: 0.04, f: 0.0}
  - {x: [0.16, 0.15, 0.88], v: 0.04, f: 0.0}
