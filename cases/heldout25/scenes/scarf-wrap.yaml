# cases/heldout25: held-back set, never tune on it (see README.md)
name: scarf-wrap
description: Wrap a wool scarf twice around the neck of a seated person and tuck the end in under the chin.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  left shoulder: [0.88, -0.21, 1.16]
  right shoulder: [0.88, 0.21, 1.16]
  back of the neck: [0.91, 0.0, 1.30]
  chin: [0.78, 0.0, 1.28]
waypoints:
  - {x: [0.35, -0.10, 1.10], v: 0.05, f: 0.0}
  - {x: [0.72, -0.26, 1.27], v: 0.05, f: 0.0}
  - {x: [0.87, -0.21, 1.19], v: 0.03, f: 1.5}
  - {x: [0.93, 0.00, 1.32], v: 0.03, f: 1.5}
  - {x: [0.87, 0.21, 1.19], v: 0.03, f: 1.5}
  - {x: [0.75, 0.02, 1.24], v: 0.03, f: 1.0}
  - {x: [0.86, -0.22, 1.20], v: 0.03, f: 1.5}
  - {x: [0.93, 0.01, 1.33], v: 0.03, f: 1.5}
  - {x: [0.86, 0.22, 1.20], v: 0.03, f: 1.5}
  - {x: [0.76, 0.04, 1.23], v: 0.03, f: 1.0}
  - {x: [0.64, 0.06, 1.22], v: 0.05, f: 0.0}
  - {x: [0.35, -0.10, 1.10], v: 0.05, f: 0.0}
