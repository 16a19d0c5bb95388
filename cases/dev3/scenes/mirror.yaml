name: mirror
description: Polish a bathroom mirror on the wall in three horizontal strokes, past a towel hook, a light switch and a soap dispenser.
frame:
  up: [0, 0, 1]
  left: [-1, 0, 0]
  forward: [0, 1, 0]
landmarks:
  towel hook: [-0.25, 0.80, 1.55]
  light switch: [0.30, 0.80, 1.40]
  soap dispenser: [0.05, 0.78, 1.08]
waypoints:
  - {x: [0.00, 0.55, 1.30], v: 0.05, f: 0.0}
  - {x: [-0.25, 0.76, 1.50], v: 0.05, f: 0.0}
  - {x: [-0.25, 0.80, 1.50], v: 0.04, f: 4.0}
  - {x: [0.00, 0.80, 1.50], v: 0.04, f: 4.0}
  - {x: [0.25, 0.80, 1.50], v: 0.04, f: 4.0}
  - {x: [0.25, 0.80, 1.35], v: 0.04, f: 4.0}
  - {x: [0.00, 0.80, 1.35], v: 0.04, f: 4.0}
  - {x: [-0.25, 0.80, 1.35], v: 0.04, f: 4.0}
  - {x: [-0.25, 0.80, 1.20], v: 0.04, f: 4.0}
  - {x: [0.00, 0.80, 1.15], v: 0.04, f: 4.0}
  - {x: [0.25, 0.80, 1.20], v: 0.04, f: 4.0}
  - {x: [0.25, 0.74, 1.20], v: 0.05, f: 0.0}
  - {x: [0.00, 0.55, 1.30], v: 0.05, f: 0.0}
