name: stethoscope-back
description: Listen to the lungs with a stethoscope at four spots on the back of a seated person (upper left, upper right, lower left, lower right), pressing and holding still at each.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
landmarks:
  neck: [0.60, 0.00, 1.42]
  left shoulder blade: [0.58, 0.12, 1.18]
  right shoulder blade: [0.58, -0.12, 1.18]
  left lower back: [0.58, 0.12, 0.94]
  right lower back: [0.58, -0.12, 0.94]
  left shoulder: [0.64, 0.21, 1.33]
  right shoulder: [0.64, -0.21, 1.33]
waypoints:
  - {t: 0.0, x: [0.25, 0.00, 1.10], v: 0.05, f: 0.0}
  - {t: 5.11, x: [0.45, 0.08, 1.18], v: 0.04, f: 0.0}
  - {t: 9.59, x: [0.575, 0.12, 1.21], v: 0.02, f: 3.0}
  - {t: 13.59, x: [0.575, 0.12, 1.20], v: 0.005, f: 3.0}
  - {t: 21.14, x: [0.52, 0.00, 1.20], v: 0.03, f: 0.0}
  - {t: 26.43, x: [0.575, -0.12, 1.21], v: 0.02, f: 3.0}
  - {t: 30.43, x: [0.575, -0.12, 1.20], v: 0.005, f: 3.0}
  - {t: 41.81, x: [0.50, 0.00, 1.06], v: 0.03, f: 0.0}
  - {t: 49.77, x: [0.575, 0.12, 0.92], v: 0.02, f: 3.0}
  - {t: 53.77, x: [0.575, 0.12, 0.91], v: 0.005, f: 3.0}
  - {t: 61.33, x: [0.52, 0.00, 0.92], v: 0.03, f: 0.0}
  - {t: 66.61, x: [0.575, -0.12, 0.92], v: 0.02, f: 3.0}
  - {t: 70.61, x: [0.575, -0.12, 0.91], v: 0.005, f: 3.0}
  - {t: 77.96, x: [0.45, -0.06, 1.00], v: 0.04, f: 0.0}
  - {t: 83.11, x: [0.25, 0.00, 1.10], v: 0.05, f: 0.0}
