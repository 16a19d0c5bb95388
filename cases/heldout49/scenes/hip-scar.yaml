name: hip-scar
description: Friction massage along a healed hip-replacement scar, first at the hip end then lower down the outer thigh, person lying on their right side.
landmarks:
  left hip: [0.60, 0.005, 0.78]
  left thigh: [0.62, -0.25, 0.76]
  left knee: [0.64, -0.50, 0.73]
  right knee: [0.60, -0.50, 0.58]
  left ankle: [0.66, -0.88, 0.70]
  lower back: [0.78, 0.10, 0.72]
waypoints:
  - {x: [0.30, -0.10, 1.00], v: 0.04, f: 0.0}
  - {x: [0.57, 0.02, 0.90], v: 0.04, f: 0.0}
  - {x: [0.60, 0.03, 0.80], v: 0.02, f: 5.0}
  - {x: [0.60, -0.02, 0.80], v: 0.02, f: 5.0}
  - {x: [0.60, 0.03, 0.80], v: 0.02, f: 5.0}
  - {x: [0.60, -0.02, 0.80], v: 0.02, f: 5.0}
  - {x: [0.62, -0.23, 0.78], v: 0.02, f: 5.0}
  - {x: [0.62, -0.27, 0.78], v: 0.02, f: 5.0}
  - {x: [0.62, -0.23, 0.78], v: 0.02, f: 5.0}
  - {x: [0.62, -0.27, 0.78], v: 0.02, f: 5.0}
  - {x: [0.60, -0.25, 0.90], v: 0.04, f: 0.0}
  - {x: [0.30, -0.10, 1.00], v: 0.04, f: 0.0}
