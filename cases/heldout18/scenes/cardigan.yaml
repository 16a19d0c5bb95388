name: cardigan
description: Seated dressing. Draw a cardigan's right sleeve from past the hand up the right arm, over the right shoulder, round the back of the neck to the left shoulder, then let go and withdraw.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [1, 0, 0]
landmarks:
  right wrist: [0.46, -0.28, 0.95]
  right elbow: [0.22, -0.26, 1.00]
  right shoulder: [0.02, -0.20, 1.12]
  back of the neck: [-0.06, 0.0, 1.22]
  left shoulder: [0.02, 0.20, 1.12]
waypoints:
  - {x: [0.80, -0.32, 1.10], v: 0.05, f: 0.0}
  - {x: [0.62, -0.29, 1.00], v: 0.04, f: 0.0}
  - {x: [0.50, -0.285, 0.98], v: 0.03, f: 2.0}
  - {x: [0.45, -0.28, 0.985], v: 0.03, f: 3.0}
  - {x: [0.30, -0.27, 1.02], v: 0.03, f: 3.0}
  - {x: [0.22, -0.26, 1.035], v: 0.03, f: 3.0}
  - {x: [0.08, -0.22, 1.14], v: 0.03, f: 3.0}
  - {x: [0.01, -0.20, 1.17], v: 0.03, f: 2.5}
  - {x: [-0.05, -0.03, 1.27], v: 0.03, f: 2.0}
  - {x: [-0.05, 0.03, 1.27], v: 0.03, f: 2.0}
  - {x: [0.01, 0.19, 1.17], v: 0.03, f: 2.0}
  - {x: [0.08, 0.24, 1.30], v: 0.04, f: 0.0}
  - {x: [0.45, 0.10, 1.35], v: 0.05, f: 0.0}
  - {x: [0.80, -0.32, 1.10], v: 0.05, f: 0.0}
