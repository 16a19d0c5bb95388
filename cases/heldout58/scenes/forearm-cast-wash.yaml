# cases/heldout58: held-back set, never tune on it (see README.md)
name: forearm-cast-wash
description: Wash the skin left uncovered by a right forearm cast (the fingers, then from the elbow up the upper arm), lifting clear over the cast.
landmarks:
  right fingers: [0.30, -0.27, 0.75]
  right wrist: [0.46, -0.26, 0.76]
  cast: [0.58, -0.25, 0.78]
  right elbow: [0.74, -0.24, 0.80]
  right upper arm: [0.84, -0.22, 0.95]
  right shoulder: [0.92, -0.20, 1.10]
  left hand: [0.38, 0.14, 0.75]
  left elbow: [0.70, 0.12, 0.78]
  mouth: [0.82, -0.04, 1.26]
waypoints:
  - {x: [0.25, -0.27, 0.95], v: 0.05, f: 0.0}
  - {x: [0.30, -0.27, 0.88], v: 0.05, f: 0.0}
  - {x: [0.29, -0.27, 0.77], v: 0.03, f: 2.0}
  - {x: [0.36, -0.27, 0.77], v: 0.03, f: 2.0}
  - {x: [0.29, -0.27, 0.77], v: 0.03, f: 2.0}
  - {x: [0.36, -0.27, 0.77], v: 0.03, f: 2.0}
  - {x: [0.40, -0.26, 0.90], v: 0.05, f: 0.0}
  - {x: [0.60, -0.25, 0.87], v: 0.05, f: 0.0}
  - {x: [0.74, -0.24, 0.83], v: 0.03, f: 3.0}
  - {x: [0.83, -0.22, 0.96], v: 0.03, f: 3.0}
  - {x: [0.75, -0.24, 0.84], v: 0.03, f: 3.0}
  - {x: [0.83, -0.22, 0.97], v: 0.03, f: 3.0}
  - {x: [0.70, -0.26, 1.08], v: 0.05, f: 0.0}
  - {x: [0.45, -0.28, 1.02], v: 0.05, f: 0.0}
  - {x: [0.25, -0.27, 0.95], v: 0.05, f: 0.0}
