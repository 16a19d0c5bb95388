name: gown-sleeves
description: >-
  Putting on a front-opening hospital gown for a seated person holding both arms out: the right
  sleeve is drawn from the hand over the wrist and elbow up onto the shoulder, then the robot
  crosses over and does the same on the left arm, and moves away.
landmarks:
  right hand: [0.36, 0.24, 0.84]
  right wrist: [0.44, 0.24, 0.84]
  right elbow: [0.69, 0.23, 0.87]
  right shoulder: [0.86, 0.20, 1.12]
  left hand: [0.36, -0.24, 0.84]
  left wrist: [0.44, -0.24, 0.84]
  left elbow: [0.69, -0.23, 0.87]
  left shoulder: [0.86, -0.20, 1.12]
waypoints:
  - {x: [0.20, 0.00, 0.98], v: 0.05, f: 0.0}
  - {x: [0.25, 0.25, 0.88], v: 0.04, f: 0.0}
  - {x: [0.35, 0.24, 0.87], v: 0.03, f: 1.5}
  - {x: [0.39, 0.24, 0.87], v: 0.03, f: 2.0}
  - {x: [0.45, 0.24, 0.87], v: 0.03, f: 2.0}
  - {x: [0.68, 0.23, 0.90], v: 0.03, f: 2.0}
  - {x: [0.72, 0.225, 0.92], v: 0.03, f: 2.0}
  - {x: [0.84, 0.21, 1.15], v: 0.03, f: 2.0}
  - {x: [0.87, 0.17, 1.16], v: 0.03, f: 1.5}
  - {x: [0.74, 0.22, 1.22], v: 0.04, f: 0.0}
  - {x: [0.30, 0.00, 1.00], v: 0.05, f: 0.0}
  - {x: [0.25, -0.25, 0.88], v: 0.04, f: 0.0}
  - {x: [0.35, -0.24, 0.87], v: 0.03, f: 1.5}
  - {x: [0.39, -0.24, 0.87], v: 0.03, f: 2.0}
  - {x: [0.45, -0.24, 0.87], v: 0.03, f: 2.0}
  - {x: [0.68, -0.23, 0.90], v: 0.03, f: 2.0}
  - {x: [0.72, -0.225, 0.92], v: 0.03, f: 2.0}
  - {x: [0.84, -0.21, 1.15], v: 0.03, f: 2.0}
  - {x: [0.87, -0.17, 1.16], v: 0.03, f: 1.5}
  - {x: [0.74, -0.22, 1.22], v: 0.04, f: 0.0}
  - {x: [0.45, -0.10, 1.10], v: 0.05, f: 0.0}
  - {x: [0.20, 0.00, 0.98], v: 0.05, f: 0.0}
