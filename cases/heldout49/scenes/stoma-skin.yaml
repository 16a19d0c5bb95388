name: stoma-skin
description: Clean the skin around a right-sided stoma with a damp gauze in a ring, then pat it dry, person seated holding their top up.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
landmarks:
  stoma: [0.58, 0.08, 0.76]
  belly button: [0.57, 0.0, 0.87]
  right hip: [0.64, 0.17, 0.62]
  left hip: [0.64, -0.17, 0.62]
  right hand: [0.50, 0.12, 1.00]
  left hand: [0.50, -0.12, 1.00]
waypoints:
  - {x: [0.30, 0.04, 0.95], v: 0.04, f: 0.0}
  - {x: [0.47, 0.08, 0.80], v: 0.04, f: 0.0}
  - {x: [0.575, 0.08, 0.79], v: 0.02, f: 2.0}
  - {x: [0.575, 0.11, 0.76], v: 0.02, f: 2.0}
  - {x: [0.575, 0.08, 0.73], v: 0.02, f: 2.0}
  - {x: [0.575, 0.05, 0.76], v: 0.02, f: 2.0}
  - {x: [0.575, 0.08, 0.79], v: 0.02, f: 2.0}
  - {x: [0.47, 0.08, 0.80], v: 0.04, f: 0.0}
  - {x: [0.575, 0.11, 0.76], v: 0.02, f: 1.5}
  - {x: [0.575, 0.08, 0.73], v: 0.02, f: 1.5}
  - {x: [0.575, 0.05, 0.76], v: 0.02, f: 1.5}
  - {x: [0.47, 0.08, 0.80], v: 0.04, f: 0.0}
  - {x: [0.30, 0.04, 0.95], v: 0.04, f: 0.0}
