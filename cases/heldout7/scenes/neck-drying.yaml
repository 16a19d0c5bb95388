# cases/heldout7: held-back set, never tune on it (see README.md)
name: neck-drying
description: Towel-dry the shoulders and the back of neck of a seated person after a hair wash, two passes from behind.
frame:
  up: [0, 0, 1]
  down: [0, 0, -1]
  left: [0, -1, 0]
  right: [0, 1, 0]
  forward: [-1, 0, 0]
  back: [1, 0, 0]
landmarks:
  back of neck: [0.90, 0.0, 1.16]
  left shoulder: [0.86, -0.21, 1.05]
  right shoulder: [0.86, 0.21, 1.05]
waypoints:
  - {x: [1.10, 0.35, 1.40], v: 0.04, f: 0.0}
  - {x: [0.88, 0.21, 1.20], v: 0.04, f: 0.0}
  - {x: [0.86, 0.21, 1.08], v: 0.03, f: 3.0}
  - {x: [0.92, 0.00, 1.16], v: 0.03, f: 2.5}
  - {x: [0.86, -0.21, 1.08], v: 0.03, f: 3.0}
  - {x: [0.88, -0.21, 1.22], v: 0.04, f: 0.0}
  - {x: [1.02, 0.00, 1.28], v: 0.04, f: 0.0}
  - {x: [0.88, 0.21, 1.20], v: 0.04, f: 0.0}
  - {x: [0.86, 0.21, 1.08], v: 0.03, f: 3.0}
  - {x: [0.92, 0.00, 1.16], v: 0.03, f: 2.5}
  - {x: [0.86, -0.21, 1.08], v: 0.03, f: 3.0}
  - {x: [0.88, -0.21, 1.22], v: 0.04, f: 0.0}
  - {x: [1.10, -0.35, 1.40], v: 0.04, f: 0.0}
  - {x: [1.10, 0.35, 1.40], v: 0.04, f: 0.0}
