name: leg-shave
description: Shave the right shin with an electric shaver, ankle up to knee, three strokes; seated, legs on a footstool.
frame:                     # the seated person's frame; they face the robot (-x)
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right ankle: [0.45, 0.12, 0.52]
  right knee: [0.85, 0.12, 0.56]
  left ankle: [0.45, -0.11, 0.52]
  left knee: [0.85, -0.11, 0.56]
waypoints:
  - {x: [0.25, 0.00, 0.85], v: 0.04, f: 0.0}
  - {x: [0.45, 0.12, 0.68], v: 0.04, f: 0.0}
  - {x: [0.45, 0.12, 0.56], v: 0.02, f: 2.0}
  - {x: [0.85, 0.12, 0.60], v: 0.02, f: 2.0}
  - {x: [0.85, 0.12, 0.74], v: 0.04, f: 0.0}
  - {x: [0.45, 0.15, 0.68], v: 0.04, f: 0.0}
  - {x: [0.45, 0.15, 0.56], v: 0.02, f: 2.0}
  - {x: [0.85, 0.15, 0.60], v: 0.02, f: 2.0}
  - {x: [0.85, 0.15, 0.74], v: 0.04, f: 0.0}
  - {x: [0.45, 0.07, 0.68], v: 0.04, f: 0.0}
  - {x: [0.45, 0.07, 0.56], v: 0.02, f: 2.0}
  - {x: [0.85, 0.07, 0.60], v: 0.02, f: 2.0}
  - {x: [0.85, 0.07, 0.74], v: 0.04, f: 0.0}
  - {x: [0.55, 0.00, 0.85], v: 0.04, f: 0.0}
  - {x: [0.25, 0.00, 0.85], v: 0.04, f: 0.0}
