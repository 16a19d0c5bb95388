name: bandage
description: Wind a compression bandage up the left lower leg, from the foot past the ankle to just below the knee, with the leg resting on a footstool.
landmarks:
  left foot: [0.95, 0.12, 0.30]
  left ankle: [0.72, 0.12, 0.38]
  left knee: [0.35, 0.12, 0.46]
  right foot: [0.95, -0.14, 0.30]
  right knee: [0.35, -0.14, 0.46]
waypoints:
  - {x: [1.00, 0.45, 0.70], v: 0.05, f: 0.0}
  - {x: [0.97, 0.16, 0.42], v: 0.05, f: 0.0}
  - {x: [1.02, 0.12, 0.33], v: 0.03, f: 3.0}
  - {x: [0.95, 0.12, 0.35], v: 0.03, f: 3.0}
  - {x: [0.74, 0.12, 0.42], v: 0.03, f: 4.0}
  - {x: [0.68, 0.12, 0.43], v: 0.03, f: 4.0}
  - {x: [0.43, 0.12, 0.50], v: 0.03, f: 3.0}
  - {x: [0.40, 0.12, 0.51], v: 0.03, f: 3.0}
  - {x: [0.42, 0.40, 0.75], v: 0.05, f: 0.0}
  - {x: [0.80, 0.50, 0.85], v: 0.05, f: 0.0}
