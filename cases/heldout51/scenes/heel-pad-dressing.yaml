name: heel-pad-dressing
description: >-
  Put a foam pressure-relief pad on each heel of a person sitting with both legs up on a
  footstool: press the pad onto the back of the right heel and smooth its edges round the heel
  and up to the ankle, then do the same on the left heel, then back away.
landmarks:
  right toes: [0.58, 0.15, 0.64]
  right heel: [0.60, 0.15, 0.45]
  right ankle: [0.65, 0.15, 0.53]
  right knee: [1.02, 0.15, 0.56]
  left toes: [0.58, -0.15, 0.64]
  left heel: [0.60, -0.15, 0.45]
  left ankle: [0.65, -0.15, 0.53]
  left knee: [1.02, -0.15, 0.56]
waypoints:
  - {x: [0.30, 0.00, 0.80], v: 0.05, f: 0.0}
  - {x: [0.46, 0.12, 0.56], v: 0.04, f: 0.0}
  - {x: [0.57, 0.15, 0.46], v: 0.02, f: 3.0}
  - {x: [0.58, 0.20, 0.47], v: 0.02, f: 2.0}
  - {x: [0.58, 0.10, 0.47], v: 0.02, f: 2.0}
  - {x: [0.62, 0.15, 0.52], v: 0.02, f: 2.0}
  - {x: [0.46, 0.06, 0.60], v: 0.04, f: 0.0}
  - {x: [0.46, -0.06, 0.60], v: 0.04, f: 0.0}
  - {x: [0.57, -0.15, 0.46], v: 0.02, f: 3.0}
  - {x: [0.58, -0.10, 0.47], v: 0.02, f: 2.0}
  - {x: [0.58, -0.20, 0.47], v: 0.02, f: 2.0}
  - {x: [0.62, -0.15, 0.52], v: 0.02, f: 2.0}
  - {x: [0.46, -0.08, 0.62], v: 0.04, f: 0.0}
  - {x: [0.36, -0.03, 0.72], v: 0.05, f: 0.0}
  - {x: [0.30, 0.00, 0.80], v: 0.05, f: 0.0}
