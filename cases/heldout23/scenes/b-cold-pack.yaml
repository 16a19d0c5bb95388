# cases/heldout23: held-back set, never tune on it (see README.md)
name: cold-pack
description: Glide a cold pack over the right knee, then over the right ankle; the right leg rests on a footstool.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right thigh: [0.80, 0.12, 0.56]
  right knee: [0.56, 0.12, 0.53]
  right shin: [0.34, 0.12, 0.49]
  right ankle: [0.12, 0.12, 0.45]
waypoints:
  - {x: [0.30, 0.32, 0.85], v: 0.04, f: 0.0}
  - {x: [0.56, 0.12, 0.70], v: 0.04, f: 0.0}
  - {x: [0.57, 0.12, 0.575], v: 0.03, f: 4.0}
  - {x: [0.53, 0.10, 0.575], v: 0.03, f: 4.0}
  - {x: [0.58, 0.15, 0.575], v: 0.03, f: 4.0}
  - {x: [0.53, 0.13, 0.575], v: 0.03, f: 4.0}
  - {x: [0.58, 0.10, 0.575], v: 0.03, f: 4.0}
  - {x: [0.54, 0.12, 0.72], v: 0.04, f: 0.0}
  - {x: [0.15, 0.12, 0.63], v: 0.04, f: 0.0}
  - {x: [0.14, 0.12, 0.495], v: 0.03, f: 3.0}
  - {x: [0.10, 0.10, 0.495], v: 0.03, f: 3.0}
  - {x: [0.15, 0.14, 0.495], v: 0.03, f: 3.0}
  - {x: [0.11, 0.12, 0.495], v: 0.03, f: 3.0}
  - {x: [0.16, 0.12, 0.67], v: 0.04, f: 0.0}
  - {x: [0.30, 0.32, 0.85], v: 0.04, f: 0.0}
