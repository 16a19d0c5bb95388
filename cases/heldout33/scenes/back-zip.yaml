name: back-zip
description: Do up the zip at the back of a dress from the small of the back to the neck, fasten the hook, then smooth the fabric down the back.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
landmarks:
  lower back: [0.56, 0.0, 1.00]
  middle of the back: [0.56, 0.0, 1.17]
  upper back: [0.565, 0.0, 1.31]
  back of the neck: [0.58, 0.0, 1.45]
  left shoulder: [0.62, 0.19, 1.40]
  right shoulder: [0.62, -0.19, 1.40]
  left hip: [0.60, 0.17, 0.93]
  right hip: [0.60, -0.17, 0.93]
waypoints:
  - {x: [0.30, 0.0, 1.05], v: 0.05, f: 0.0}
  - {x: [0.45, 0.0, 0.99], v: 0.04, f: 0.0}
  - {x: [0.545, 0.0, 0.98], v: 0.02, f: 3.0}
  - {x: [0.545, 0.0, 1.07], v: 0.03, f: 3.0}
  - {x: [0.55, 0.0, 1.17], v: 0.03, f: 3.0}
  - {x: [0.555, 0.0, 1.30], v: 0.03, f: 3.0}
  - {x: [0.57, 0.0, 1.43], v: 0.02, f: 4.0}
  - {x: [0.45, 0.0, 1.47], v: 0.04, f: 0.0}
  - {x: [0.42, 0.0, 1.32], v: 0.05, f: 0.0}
  - {x: [0.545, 0.0, 1.29], v: 0.03, f: 4.0}
  - {x: [0.55, 0.0, 1.16], v: 0.03, f: 4.0}
  - {x: [0.55, 0.0, 1.02], v: 0.03, f: 4.0}
  - {x: [0.43, 0.0, 1.00], v: 0.04, f: 0.0}
  - {x: [0.30, 0.0, 1.05], v: 0.05, f: 0.0}
