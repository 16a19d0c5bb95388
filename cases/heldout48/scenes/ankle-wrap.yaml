name: ankle-wrap
description: Smooth a freshly applied elastic support bandage on the right ankle, the leg resting straight on a footstool with the person facing the robot; three pressing strokes from the top of the foot over the front of the ankle onto the shin.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right foot: [0.40, 0.12, 0.53]
  right ankle: [0.56, 0.12, 0.48]
  right shin: [0.80, 0.12, 0.50]
  right knee: [1.04, 0.12, 0.52]
  left ankle: [0.60, -0.16, 0.12]
  left knee: [1.00, -0.16, 0.48]
waypoints:
  - {x: [0.30, 0.10, 0.80], v: 0.05, f: 0.0}
  - {x: [0.42, 0.12, 0.66], v: 0.05, f: 0.0}
  - {x: [0.41, 0.12, 0.555], v: 0.03, f: 4.0}
  - {x: [0.56, 0.12, 0.515], v: 0.03, f: 4.0}
  - {x: [0.73, 0.12, 0.525], v: 0.03, f: 4.0}
  - {x: [0.73, 0.12, 0.65], v: 0.05, f: 0.0}
  - {x: [0.42, 0.12, 0.66], v: 0.05, f: 0.0}
  - {x: [0.41, 0.12, 0.555], v: 0.03, f: 4.0}
  - {x: [0.56, 0.12, 0.515], v: 0.03, f: 4.0}
  - {x: [0.77, 0.12, 0.525], v: 0.03, f: 4.0}
  - {x: [0.77, 0.12, 0.65], v: 0.05, f: 0.0}
  - {x: [0.42, 0.12, 0.66], v: 0.05, f: 0.0}
  - {x: [0.41, 0.12, 0.555], v: 0.03, f: 4.0}
  - {x: [0.56, 0.12, 0.515], v: 0.03, f: 4.0}
  - {x: [0.81, 0.12, 0.525], v: 0.03, f: 4.0}
  - {x: [0.81, 0.12, 0.66], v: 0.05, f: 0.0}
  - {x: [0.55, 0.10, 0.80], v: 0.05, f: 0.0}
  - {x: [0.30, 0.10, 0.80], v: 0.05, f: 0.0}
