name: roll-on-deodorant
description: >-
  Put roll-on deodorant on both armpits of a seated person who holds both arms raised: a few
  up-and-down strokes in the left armpit, across the front to the right armpit for the same,
  then back out. The person faces the robot; directions are the person's own.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  left armpit: [0.85, -0.20, 1.05]
  right armpit: [0.85, 0.20, 1.05]
  left shoulder: [0.90, -0.24, 1.22]
  right shoulder: [0.90, 0.24, 1.22]
  left elbow: [0.86, -0.36, 1.36]
  right elbow: [0.86, 0.36, 1.36]
  chest: [0.78, 0.00, 1.12]
waypoints:
  - {x: [0.50, -0.05, 1.00], v: 0.04, f: 0.0}
  - {x: [0.70, -0.20, 1.00], v: 0.04, f: 0.0}
  - {x: [0.83, -0.20, 1.09], v: 0.025, f: 2.0}
  - {x: [0.83, -0.20, 1.01], v: 0.025, f: 2.0}
  - {x: [0.83, -0.20, 1.09], v: 0.025, f: 2.0}
  - {x: [0.83, -0.20, 1.01], v: 0.025, f: 2.0}
  - {x: [0.70, -0.15, 1.00], v: 0.04, f: 0.0}
  - {x: [0.70, 0.15, 1.00], v: 0.04, f: 0.0}
  - {x: [0.83, 0.20, 1.09], v: 0.025, f: 2.0}
  - {x: [0.83, 0.20, 1.01], v: 0.025, f: 2.0}
  - {x: [0.83, 0.20, 1.09], v: 0.025, f: 2.0}
  - {x: [0.83, 0.20, 1.01], v: 0.025, f: 2.0}
  - {x: [0.70, 0.20, 1.00], v: 0.04, f: 0.0}
  - {x: [0.50, 0.05, 1.00], v: 0.04, f: 0.0}
