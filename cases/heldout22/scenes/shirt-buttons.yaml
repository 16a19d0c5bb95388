name: shirt-buttons
description: Do up the buttons of a shirt front from the collar down to the belly button, person seated facing the robot.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  chin: [0.83, 0.0, 1.34]
  neck: [0.80, 0.0, 1.22]
  breastbone: [0.78, 0.0, 0.98]
  belly button: [0.76, 0.0, 0.72]
waypoints:
  - {x: [0.35, 0.0, 1.05], v: 0.04, f: 0.0}
  - {x: [0.60, 0.0, 1.22], v: 0.04, f: 0.0}
  - {x: [0.77, 0.0, 1.20], v: 0.02, f: 2.0}
  - {x: [0.77, 0.0, 1.13], v: 0.02, f: 2.0}
  - {x: [0.76, 0.0, 1.00], v: 0.02, f: 2.0}
  - {x: [0.75, 0.0, 0.91], v: 0.02, f: 2.0}
  - {x: [0.74, 0.0, 0.80], v: 0.02, f: 2.0}
  - {x: [0.74, 0.0, 0.73], v: 0.02, f: 2.0}
  - {x: [0.62, 0.0, 0.78], v: 0.04, f: 0.0}
  - {x: [0.48, 0.0, 0.92], v: 0.04, f: 0.0}
  - {x: [0.35, 0.0, 1.05], v: 0.04, f: 0.0}
