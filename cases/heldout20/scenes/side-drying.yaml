# cases/heldout20: held-back set, never tune on it (see README.md)
name: side-drying
description: Pat dry the right side of the body (hip to armpit) after a shower, standing at a grab rail; a front strip upward, then a back strip.
frame:                    # the person faces -y, their right side toward the robot
  up: [0, 0, 1]
  forward: [0, -1, 0]
  left: [1, 0, 0]
landmarks:
  right hip: [0.55, 0.0, 0.92]
  right ribs: [0.55, 0.0, 1.14]
  right armpit: [0.57, 0.0, 1.36]
waypoints:
  - {x: [0.30, 0.00, 1.10], v: 0.04, f: 0.0}
  - {x: [0.42, -0.04, 0.95], v: 0.04, f: 0.0}
  - {x: [0.555, -0.04, 0.92], v: 0.025, f: 4.0}
  - {x: [0.555, -0.04, 1.14], v: 0.025, f: 4.0}
  - {x: [0.575, -0.04, 1.36], v: 0.025, f: 4.0}
  - {x: [0.44, 0.00, 1.36], v: 0.04, f: 0.0}
  - {x: [0.44, 0.04, 0.95], v: 0.04, f: 0.0}
  - {x: [0.555, 0.04, 0.92], v: 0.025, f: 4.0}
  - {x: [0.555, 0.04, 1.14], v: 0.025, f: 4.0}
  - {x: [0.575, 0.04, 1.36], v: 0.025, f: 4.0}
  - {x: [0.44, 0.02, 1.40], v: 0.04, f: 0.0}
  - {x: [0.34, 0.00, 1.25], v: 0.04, f: 0.0}
  - {x: [0.30, 0.00, 1.10], v: 0.04, f: 0.0}
