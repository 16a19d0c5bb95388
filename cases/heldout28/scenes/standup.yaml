name: standup
description: Help a seated person stand up from a chair, supporting at the right hip and then pushing gently at the lower back.
frame:
  up: [0, 0, 1]
  down: [0, 0, -1]
  forward: [1, 0, 0]
  back: [-1, 0, 0]
  left: [0, 1, 0]
  right: [0, -1, 0]
landmarks:
  right hip: [0.0, -0.17, 0.50]
  left hip: [0.0, 0.17, 0.50]
  lower back: [-0.12, 0.0, 0.62]
  right knee: [0.45, -0.15, 0.52]
  left knee: [0.45, 0.15, 0.52]
waypoints:
  - {x: [-0.40, -0.45, 0.85], v: 0.05, f: 0.0}
  - {x: [-0.15, -0.32, 0.62], v: 0.05, f: 0.0}
  - {x: [-0.03, -0.23, 0.52], v: 0.03, f: 3.0}
  - {x: [-0.05, -0.20, 0.54], v: 0.03, f: 4.0}
  - {x: [-0.14, -0.03, 0.62], v: 0.03, f: 5.0}
  - {x: [-0.10, -0.02, 0.68], v: 0.03, f: 5.0}
  - {x: [-0.30, -0.30, 0.85], v: 0.05, f: 0.0}
  - {x: [-0.45, -0.50, 0.90], v: 0.05, f: 0.0}
