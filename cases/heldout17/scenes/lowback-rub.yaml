name: lowback-rub
description: Rub across the lower back from hip to hip while the person sits leaning forward, then lift off.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
landmarks:
  lower back: [0.5, 0.0, 0.9]
  left hip: [0.5, 0.17, 0.8]
  right hip: [0.5, -0.17, 0.8]
  upper back: [0.5, 0.0, 1.15]
  left shoulder blade: [0.5, 0.12, 1.25]
  right shoulder blade: [0.5, -0.12, 1.25]
waypoints:
- {x: [0.78, 0.0, 1.02], v: 0.05, f: 0.0}
- {x: [0.64, 0.0, 0.95], v: 0.04, f: 0.0}
- {x: [0.52, 0.0, 0.91], v: 0.03, f: 7.0}
- {x: [0.52, 0.14, 0.84], v: 0.03, f: 4.0}
- {x: [0.52, 0.0, 0.91], v: 0.03, f: 7.0}
- {x: [0.52, -0.14, 0.84], v: 0.03, f: 4.0}
- {x: [0.52, 0.0, 0.91], v: 0.03, f: 7.0}
- {x: [0.52, 0.14, 0.84], v: 0.03, f: 4.0}
- {x: [0.52, 0.0, 0.91], v: 0.03, f: 7.0}
- {x: [0.64, 0.0, 0.97], v: 0.04, f: 0.0}
- {x: [0.78, 0.0, 1.06], v: 0.05, f: 0.0}
