# cases/heldout10: held-back set, never tune on it (see README.md)
name: back-washing
description: Wash down the back from the neck to the lower back, twice, the person sitting facing away.
frame:
  up: [0, 0, 1]
  down: [0, 0, -1]
  left: [0, 1, 0]
  right: [0, -1, 0]
landmarks:
  back of the neck: [0.60, 0.0, 1.30]
  left shoulder blade: [0.62, 0.10, 1.15]
  right shoulder blade: [0.62, -0.10, 1.15]
  lower back: [0.62, 0.0, 0.90]
waypoints:
  - {x: [0.30, 0.0, 1.20], v: 0.04, f: 0.0}
  - {x: [0.45, 0.0, 1.32], v: 0.04, f: 0.0}
  - {x: [0.58, 0.0, 1.28], v: 0.03, f: 3.0}
  - {x: [0.58, 0.08, 1.15], v: 0.03, f: 3.0}
  - {x: [0.58, 0.0, 0.92], v: 0.03, f: 3.0}
  - {x: [0.42, 0.0, 0.95], v: 0.04, f: 0.0}
  - {x: [0.45, 0.0, 1.32], v: 0.04, f: 0.0}
  - {x: [0.58, 0.0, 1.28], v: 0.03, f: 3.0}
  - {x: [0.58, -0.08, 1.15], v: 0.03, f: 3.0}
  - {x: [0.58, 0.0, 0.92], v: 0.03, f: 3.0}
  - {x: [0.42, 0.0, 0.95], v: 0.04, f: 0.0}
  - {x: [0.30, 0.0, 1.20], v: 0.04, f: 0.0}
