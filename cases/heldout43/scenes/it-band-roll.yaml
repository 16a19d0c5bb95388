name: it-band-roll
description: >-
  Seated with the right leg resting out straight on a footstool; a padded roller works up the
  outside of the right thigh from just above the knee to the hip, three passes, lifting off
  between passes.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [1, 0, 0]
landmarks:
  right hip: [0.30, -0.21, 0.55]
  right thigh: [0.52, -0.22, 0.545]
  right knee: [0.74, -0.21, 0.52]
  right ankle: [1.16, -0.18, 0.44]
  left hip: [0.30, 0.21, 0.55]
  left knee: [0.72, 0.19, 0.53]
waypoints:
  - {x: [0.55, -0.60, 0.85], v: 0.04, f: 0.0}
  - {x: [0.68, -0.36, 0.64], v: 0.04, f: 0.0}
  - {x: [0.68, -0.235, 0.53], v: 0.03, f: 5.0}
  - {x: [0.52, -0.24, 0.545], v: 0.03, f: 5.0}
  - {x: [0.36, -0.235, 0.55], v: 0.03, f: 5.0}
  - {x: [0.36, -0.36, 0.64], v: 0.04, f: 0.0}
  - {x: [0.68, -0.36, 0.64], v: 0.04, f: 0.0}
  - {x: [0.68, -0.235, 0.53], v: 0.03, f: 5.0}
  - {x: [0.52, -0.24, 0.545], v: 0.03, f: 5.0}
  - {x: [0.36, -0.235, 0.55], v: 0.03, f: 5.0}
  - {x: [0.36, -0.36, 0.64], v: 0.04, f: 0.0}
  - {x: [0.68, -0.36, 0.64], v: 0.04, f: 0.0}
  - {x: [0.68, -0.235, 0.53], v: 0.03, f: 5.0}
  - {x: [0.52, -0.24, 0.545], v: 0.03, f: 5.0}
  - {x: [0.36, -0.235, 0.55], v: 0.03, f: 5.0}
  - {x: [0.36, -0.36, 0.64], v: 0.04, f: 0.0}
  - {x: [0.45, -0.55, 0.80], v: 0.04, f: 0.0}
  - {x: [0.55, -0.60, 0.85], v: 0.04, f: 0.0}
