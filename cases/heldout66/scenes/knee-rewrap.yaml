name: knee-rewrap
description: >-
  Smooth and press down a freshly re-wrapped crepe bandage on the right leg of a seated person
  whose leg rests on a footstool: three passes from mid-shin over the kneecap to mid-thigh.
frame:                  # the seated person's own frame (they face the robot, legs toward it)
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]   # toward their feet
landmarks:
  right ankle: [0.12, 0.12, 0.46]
  right shin: [0.32, 0.12, 0.50]
  right knee: [0.55, 0.12, 0.54]
  right thigh: [0.78, 0.12, 0.58]
  right hip: [1.00, 0.14, 0.62]
  left knee: [0.55, -0.14, 0.54]
waypoints:
  - {x: [0.20, 0.10, 0.80], v: 0.045, f: 0.0}
  - {x: [0.32, 0.12, 0.64], v: 0.045, f: 0.0}
  - {x: [0.32, 0.12, 0.51], v: 0.03, f: 4.0}
  - {x: [0.435, 0.12, 0.535], v: 0.03, f: 4.0}
  - {x: [0.55, 0.12, 0.555], v: 0.025, f: 3.0}
  - {x: [0.665, 0.12, 0.575], v: 0.03, f: 4.0}
  - {x: [0.78, 0.12, 0.595], v: 0.03, f: 4.0}
  - {x: [0.78, 0.12, 0.72], v: 0.045, f: 0.0}
  - {x: [0.32, 0.12, 0.64], v: 0.045, f: 0.0}
  - {x: [0.32, 0.12, 0.51], v: 0.03, f: 4.0}
  - {x: [0.435, 0.12, 0.535], v: 0.03, f: 4.0}
  - {x: [0.55, 0.12, 0.555], v: 0.025, f: 3.0}
  - {x: [0.665, 0.12, 0.575], v: 0.03, f: 4.0}
  - {x: [0.78, 0.12, 0.595], v: 0.03, f: 4.0}
  - {x: [0.78, 0.12, 0.72], v: 0.045, f: 0.0}
  - {x: [0.32, 0.12, 0.64], v: 0.045, f: 0.0}
  - {x: [0.32, 0.12, 0.51], v: 0.03, f: 4.0}
  - {x: [0.435, 0.12, 0.535], v: 0.03, f: 4.0}
  - {x: [0.55, 0.12, 0.555], v: 0.025, f: 3.0}
  - {x: [0.665, 0.12, 0.575], v: 0.03, f: 4.0}
  - {x: [0.78, 0.12, 0.595], v: 0.03, f: 4.0}
  - {x: [0.78, 0.12, 0.72], v: 0.045, f: 0.0}
  - {x: [0.55, 0.02, 0.85], v: 0.045, f: 0.0}
  - {x: [0.20, 0.02, 0.82], v: 0.045, f: 0.0}
