# cases/heldout25: held-back set, never tune on it (see README.md)
name: forearm-bandage
description: Wrap a support bandage on the right forearm, resting on a pillow, from the hand up to the elbow in two passes.
landmarks:
  right hand: [0.43, 0.19, 0.82]
  right wrist: [0.52, 0.20, 0.82]
  right elbow: [0.78, 0.24, 0.80]
  right shoulder: [0.92, 0.20, 1.10]
waypoints:
  - {x: [0.30, 0.05, 1.00], v: 0.04, f: 0.0}
  - {x: [0.42, 0.19, 0.95], v: 0.04, f: 0.0}
  - {x: [0.43, 0.19, 0.85], v: 0.02, f: 2.0}
  - {x: [0.52, 0.20, 0.85], v: 0.02, f: 2.5}
  - {x: [0.44, 0.19, 0.85], v: 0.02, f: 2.0}
  - {x: [0.53, 0.205, 0.85], v: 0.02, f: 2.5}
  - {x: [0.76, 0.24, 0.83], v: 0.02, f: 2.5}
  - {x: [0.76, 0.24, 0.96], v: 0.04, f: 0.0}
  - {x: [0.53, 0.20, 0.96], v: 0.04, f: 0.0}
  - {x: [0.53, 0.20, 0.85], v: 0.02, f: 2.5}
  - {x: [0.77, 0.24, 0.83], v: 0.02, f: 2.5}
  - {x: [0.76, 0.24, 0.97], v: 0.04, f: 0.0}
  - {x: [0.55, 0.10, 1.05], v: 0.04, f: 0.0}
  - {x: [0.30, 0.05, 1.00], v: 0.04, f: 0.0}
