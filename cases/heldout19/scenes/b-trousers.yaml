# cases/heldout19: held-back set, never tune on it (see README.md)
name: trousers
description: Standing at a grab rail; pull the right trouser leg up from the ankle over the knee, re-grip, and pull it up to the hip.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right ankle: [0.70, 0.13, 0.10]
  right knee: [0.70, 0.13, 0.50]
  right hip: [0.72, 0.15, 0.92]
  left knee: [0.70, -0.13, 0.50]
waypoints:
  - {x: [0.35, 0.20, 0.60], v: 0.05, f: 0.0}
  - {x: [0.52, 0.32, 0.16], v: 0.05, f: 0.0}
  - {x: [0.66, 0.18, 0.10], v: 0.03, f: 2.0}
  - {x: [0.66, 0.18, 0.49], v: 0.03, f: 2.0}
  - {x: [0.52, 0.32, 0.50], v: 0.05, f: 0.0}
  - {x: [0.66, 0.19, 0.52], v: 0.03, f: 3.0}
  - {x: [0.68, 0.20, 0.90], v: 0.03, f: 3.0}
  - {x: [0.50, 0.34, 0.98], v: 0.05, f: 0.0}
  - {x: [0.35, 0.20, 0.70], v: 0.05, f: 0.0}
