# cases/heldout47: held-back set, never tune on it (see README.md)
name: shoulder-gel
description: >-
  Rub pain-relief gel into a seated person's stiff right shoulder from behind: three strokes from
  just above the elbow up the outside of the upper arm over the top of the shoulder, then circles
  on the shoulder blade, then move away.
frame:            # the seated person's own directions (they face +x, the robot is behind them)
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [1, 0, 0]
landmarks:
  right elbow: [0.75, -0.24, 0.82]
  right upper arm: [0.75, -0.23, 0.97]
  right shoulder: [0.75, -0.19, 1.12]
  right shoulder blade: [0.64, -0.08, 1.00]
  neck: [0.70, 0.0, 1.24]
  left shoulder: [0.75, 0.19, 1.12]
waypoints:
  - {x: [0.35, -0.42, 1.00], v: 0.05, f: 0.0}
  - {x: [0.62, -0.38, 0.84], v: 0.04, f: 0.0}
  - {x: [0.74, -0.28, 0.84], v: 0.03, f: 5.0}
  - {x: [0.74, -0.27, 0.97], v: 0.03, f: 6.0}
  - {x: [0.75, -0.22, 1.15], v: 0.03, f: 6.0}
  - {x: [0.70, -0.32, 1.20], v: 0.04, f: 0.0}
  - {x: [0.64, -0.38, 0.90], v: 0.04, f: 0.0}
  - {x: [0.74, -0.28, 0.84], v: 0.03, f: 5.0}
  - {x: [0.74, -0.27, 0.97], v: 0.03, f: 6.0}
  - {x: [0.75, -0.22, 1.15], v: 0.03, f: 6.0}
  - {x: [0.70, -0.32, 1.20], v: 0.04, f: 0.0}
  - {x: [0.64, -0.38, 0.90], v: 0.04, f: 0.0}
  - {x: [0.74, -0.28, 0.84], v: 0.03, f: 5.0}
  - {x: [0.74, -0.27, 0.97], v: 0.03, f: 6.0}
  - {x: [0.75, -0.22, 1.15], v: 0.03, f: 6.0}
  - {x: [0.70, -0.32, 1.20], v: 0.04, f: 0.0}
  - {x: [0.52, -0.10, 1.12], v: 0.04, f: 0.0}
  - {x: [0.61, -0.04, 1.00], v: 0.03, f: 8.0}
  - {x: [0.61, -0.08, 1.04], v: 0.03, f: 8.0}
  - {x: [0.61, -0.12, 1.00], v: 0.03, f: 8.0}
  - {x: [0.61, -0.08, 0.96], v: 0.03, f: 8.0}
  - {x: [0.61, -0.04, 1.00], v: 0.03, f: 8.0}
  - {x: [0.61, -0.08, 1.04], v: 0.03, f: 8.0}
  - {x: [0.61, -0.12, 1.00], v: 0.03, f: 8.0}
  - {x: [0.61, -0.08, 0.96], v: 0.03, f: 8.0}
  - {x: [0.50, -0.12, 1.08], v: 0.04, f: 0.0}
  - {x: [0.40, -0.30, 1.06], v: 0.05, f: 0.0}
  - {x: [0.35, -0.42, 1.00], v: 0.05, f: 0.0}
