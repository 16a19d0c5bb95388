# cases/heldout58: held-back set, never tune on it (see README.md)
name: seated-lumbar-stretch
description: Seated lower-back stretch from behind; press into the lower back and glide down to the tailbone, then out to the left hip, then out to the right hip.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
landmarks:
  lower back: [0.55, 0.00, 0.78]
  tailbone: [0.56, 0.00, 0.54]
  left hip: [0.62, 0.18, 0.60]
  right hip: [0.62, -0.18, 0.60]
  middle of the back: [0.55, 0.00, 1.02]
  left shoulder: [0.60, 0.19, 1.24]
  right shoulder: [0.60, -0.19, 1.24]
waypoints:
  - {x: [0.25, 0.00, 0.92], v: 0.04, f: 0.0}
  - {x: [0.42, 0.00, 0.84], v: 0.04, f: 0.0}
  - {x: [0.54, 0.00, 0.79], v: 0.02, f: 6.0}
  - {x: [0.55, 0.00, 0.57], v: 0.02, f: 8.0}
  - {x: [0.44, 0.00, 0.64], v: 0.04, f: 0.0}
  - {x: [0.44, 0.04, 0.84], v: 0.04, f: 0.0}
  - {x: [0.54, 0.03, 0.79], v: 0.02, f: 6.0}
  - {x: [0.60, 0.16, 0.62], v: 0.02, f: 7.0}
  - {x: [0.50, 0.16, 0.66], v: 0.04, f: 0.0}
  - {x: [0.44, -0.04, 0.84], v: 0.04, f: 0.0}
  - {x: [0.54, -0.03, 0.79], v: 0.02, f: 6.0}
  - {x: [0.60, -0.16, 0.62], v: 0.02, f: 7.0}
  - {x: [0.50, -0.16, 0.66], v: 0.04, f: 0.0}
  - {x: [0.38, 0.00, 0.86], v: 0.04, f: 0.0}
  - {x: [0.25, 0.00, 0.92], v: 0.04, f: 0.0}
