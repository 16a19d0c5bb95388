# cases/dev4: held-back set, never tune on it (see README.md)
name: hand-massage
description: >-
  Massage the right hand resting palm-up on a cushion on the table: fingertips, palm, thumb, wrist
  and up the inside of the forearm, then back down to the fingers and lift off.
frame:                      # the seated person's own directions (they face the robot)
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]       # away from the body, toward the fingertips
landmarks:
  right fingertips: [0.36, 0.16, 0.76]
  right palm: [0.45, 0.16, 0.76]
  right thumb: [0.42, 0.22, 0.76]
  right wrist: [0.54, 0.16, 0.765]
  right forearm: [0.67, 0.15, 0.775]
  inside of the right elbow: [0.80, 0.14, 0.785]
  left wrist: [0.56, -0.22, 0.74]
waypoints:
  - {x: [0.30, 0.16, 0.95], v: 0.04, f: 0.0}
  - {x: [0.36, 0.16, 0.89], v: 0.04, f: 0.0}
  - {x: [0.37, 0.16, 0.78], v: 0.02, f: 3.0}
  - {x: [0.40, 0.17, 0.78], v: 0.02, f: 3.0}
  - {x: [0.45, 0.16, 0.78], v: 0.03, f: 6.0}
  - {x: [0.43, 0.21, 0.78], v: 0.03, f: 5.0}
  - {x: [0.46, 0.15, 0.78], v: 0.03, f: 6.0}
  - {x: [0.53, 0.16, 0.79], v: 0.03, f: 5.0}
  - {x: [0.62, 0.15, 0.795], v: 0.03, f: 7.0}
  - {x: [0.70, 0.15, 0.80], v: 0.03, f: 7.0}
  - {x: [0.54, 0.16, 0.79], v: 0.03, f: 5.0}
  - {x: [0.45, 0.16, 0.78], v: 0.03, f: 6.0}
  - {x: [0.37, 0.16, 0.78], v: 0.02, f: 3.0}
  - {x: [0.38, 0.16, 0.90], v: 0.04, f: 0.0}
  - {x: [0.30, 0.16, 0.95], v: 0.04, f: 0.0}
