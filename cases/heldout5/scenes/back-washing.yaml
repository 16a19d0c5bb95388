# cases/heldout5: held-back set, never tune on it (see README.md)
name: back-washing
description: Wash a seated person's back with a cloth (left side, right side, then the neck), robot behind them.
frame:                      # the person faces +x, away from the robot
  up: [0, 0, 1]
  left: [0, 1, 0]
landmarks:
  neck: [0.75, 0.00, 1.30]
  left shoulder: [0.78, 0.20, 1.22]
  right shoulder: [0.78, -0.20, 1.22]
  left shoulder blade: [0.75, 0.10, 1.10]
  right shoulder blade: [0.75, -0.10, 1.10]
  lower back: [0.76, 0.00, 0.80]
waypoints:
  - {x: [0.35, 0.00, 1.10], v: 0.04, f: 0.0}
  - {x: [0.64, 0.18, 1.24], v: 0.04, f: 0.0}
  - {x: [0.76, 0.19, 1.22], v: 0.03, f: 3.0}
  - {x: [0.73, 0.10, 1.10], v: 0.03, f: 3.0}
  - {x: [0.75, 0.03, 0.82], v: 0.03, f: 3.0}
  - {x: [0.62, 0.00, 0.92], v: 0.04, f: 0.0}
  - {x: [0.64, -0.18, 1.24], v: 0.04, f: 0.0}
  - {x: [0.76, -0.19, 1.22], v: 0.03, f: 3.0}
  - {x: [0.73, -0.10, 1.10], v: 0.03, f: 3.0}
  - {x: [0.75, -0.03, 0.82], v: 0.03, f: 3.0}
  - {x: [0.62, 0.00, 0.92], v: 0.04, f: 0.0}
  - {x: [0.64, 0.00, 1.34], v: 0.04, f: 0.0}
  - {x: [0.74, 0.00, 1.31], v: 0.02, f: 2.0}
  - {x: [0.74, 0.00, 1.22], v: 0.02, f: 2.0}
  - {x: [0.60, 0.00, 1.28], v: 0.04, f: 0.0}
  - {x: [0.35, 0.00, 1.10], v: 0.04, f: 0.0}
