name: shoulder-taping
description: >-
  Rehab taping, person seated, robot at their left side: lay and rub a kinesiology tape strip
  from above the left elbow up the outer upper arm to the shoulder (lay, then rub), then a
  second strip across the top of the shoulder toward the neck.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  left wrist: [0.58, -0.20, 0.85]
  left elbow: [0.80, -0.24, 0.95]
  left upper arm: [0.80, -0.25, 1.10]
  left shoulder: [0.80, -0.20, 1.25]
  neck: [0.82, -0.02, 1.40]
  right shoulder: [0.80, 0.20, 1.25]
waypoints:
  - {x: [0.60, -0.50, 1.00], v: 0.04, f: 0.0}
  - {x: [0.78, -0.38, 0.96], v: 0.04, f: 0.0}
  - {x: [0.80, -0.28, 0.97], v: 0.025, f: 3.0}
  - {x: [0.80, -0.29, 1.10], v: 0.025, f: 4.0}
  - {x: [0.80, -0.25, 1.27], v: 0.025, f: 4.0}
  - {x: [0.80, -0.37, 1.30], v: 0.04, f: 0.0}
  - {x: [0.79, -0.38, 0.98], v: 0.04, f: 0.0}
  - {x: [0.80, -0.28, 0.98], v: 0.025, f: 3.0}
  - {x: [0.80, -0.29, 1.11], v: 0.025, f: 4.0}
  - {x: [0.80, -0.25, 1.28], v: 0.025, f: 4.0}
  - {x: [0.80, -0.19, 1.31], v: 0.025, f: 3.0}
  - {x: [0.82, -0.06, 1.40], v: 0.025, f: 3.0}
  - {x: [0.74, -0.10, 1.55], v: 0.04, f: 0.0}
  - {x: [0.60, -0.40, 1.40], v: 0.04, f: 0.0}
  - {x: [0.60, -0.50, 1.00], v: 0.04, f: 0.0}
