name: counter-local
description: Wipe a counter past a kettle, a cutting board and a fruit bowl; the speaker
  faces the robot.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  electric kettle: [0.6, 0.25, 0.95]
  cutting board: [0.6, -0.05, 0.91]
  fruit bowl: [0.75, -0.3, 0.95]
  sink: [0.9, 0.2, 0.85]
waypoints:
- x: [0.3, 0.0, 1.1]
  v: 0.05
  f: 0.0
- x: [0.55, 0.3, 0.95]
  v: 0.05
  f: 0.0
- x: [0.55, 0.3, 0.9]
  v: 0.05
  f: 4.0
- x: [0.55, 0.15, 0.9]
  v: 0.05
  f: 4.0
- x: [0.55, 0.0, 0.9]
  v: 0.05
  f: 4.0
- x: [0.55, -0.15, 0.9]
  v: 0.05
  f: 4.0
- x: [0.7, -0.25, 0.9]
  v: 0.05
  f: 4.0
- x: [0.7, -0.1, 0.9]
  v: 0.05
  f: 4.0
- x: [0.7, 0.1, 0.9]
  v: 0.05
  f: 4.0
- x: [0.7, 0.1, 1.0]
  v: 0.05
  f: 0.0
- x: [0.3, 0.0, 1.1]
  v: 0.05
  f: 0.0
