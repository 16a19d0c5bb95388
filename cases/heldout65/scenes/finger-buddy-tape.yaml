name: finger-buddy-tape
description: >-
  Buddy-tape the right ring and little fingers together (one strip over the base segments, one
  over the middle segments); the right hand rests palm down on a cushion on the table.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right fingertips: [0.46, 0.16, 0.735]
  right knuckles: [0.55, 0.16, 0.745]
  right wrist: [0.64, 0.15, 0.75]
  right elbow: [0.88, 0.20, 0.78]
  right shoulder: [1.00, 0.20, 1.10]
  left hand: [0.62, -0.18, 0.74]
waypoints:
  - {x: [0.30, 0.10, 0.95], v: 0.03, f: 0.0}
  - {x: [0.52, 0.16, 0.87], v: 0.03, f: 0.0}
  - {x: [0.52, 0.13, 0.75], v: 0.015, f: 1.5}
  - {x: [0.52, 0.21, 0.75], v: 0.015, f: 1.5}
  - {x: [0.52, 0.21, 0.85], v: 0.03, f: 0.0}
  - {x: [0.48, 0.13, 0.85], v: 0.03, f: 0.0}
  - {x: [0.48, 0.13, 0.745], v: 0.015, f: 1.5}
  - {x: [0.48, 0.21, 0.745], v: 0.015, f: 1.5}
  - {x: [0.48, 0.21, 0.85], v: 0.03, f: 0.0}
  - {x: [0.40, 0.10, 0.95], v: 0.03, f: 0.0}
  - {x: [0.30, 0.10, 0.95], v: 0.03, f: 0.0}
