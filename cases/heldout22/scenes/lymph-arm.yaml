name: lymph-arm
description: Light lymphatic drainage strokes on the right arm, always toward the armpit (shoulder clearing, elbow to armpit, wrist to armpit).
landmarks:
  right wrist: [0.45, 0.32, 0.78]
  right elbow: [0.68, 0.30, 0.86]
  right armpit: [0.86, 0.17, 1.00]
  right shoulder: [0.86, 0.22, 1.12]
waypoints:
  - {x: [0.30, 0.15, 1.05], v: 0.04, f: 0.0}
  - {x: [0.70, 0.24, 1.22], v: 0.04, f: 0.0}
  - {x: [0.84, 0.24, 1.15], v: 0.02, f: 1.5}
  - {x: [0.85, 0.20, 1.14], v: 0.02, f: 1.5}
  - {x: [0.72, 0.32, 1.02], v: 0.04, f: 0.0}
  - {x: [0.68, 0.30, 0.89], v: 0.02, f: 1.5}
  - {x: [0.83, 0.20, 1.00], v: 0.02, f: 1.5}
  - {x: [0.66, 0.34, 0.98], v: 0.04, f: 0.0}
  - {x: [0.45, 0.32, 0.92], v: 0.04, f: 0.0}
  - {x: [0.45, 0.32, 0.80], v: 0.02, f: 1.5}
  - {x: [0.68, 0.30, 0.89], v: 0.02, f: 1.5}
  - {x: [0.83, 0.20, 1.00], v: 0.02, f: 1.5}
  - {x: [0.70, 0.24, 1.14], v: 0.04, f: 0.0}
  - {x: [0.50, 0.18, 1.12], v: 0.04, f: 0.0}
  - {x: [0.30, 0.15, 1.05], v: 0.04, f: 0.0}
