name: lowerleg-exfoliate
description: >-
  Exfoliate the front of the seated person's left lower leg, resting on a footstool, with a
  scrub mitt: three upward strokes from just above the ankle, over the shin, to below the knee,
  then withdraw.
landmarks:
  left ankle: [0.38, -0.15, 0.42]
  left foot: [0.28, -0.15, 0.45]
  left shin: [0.55, -0.15, 0.47]
  left knee: [0.70, -0.15, 0.50]
  right ankle: [0.38, 0.15, 0.42]
  right knee: [0.70, 0.15, 0.50]
waypoints:
  - {x: [0.30, -0.15, 0.75], v: 0.05, f: 0.0}
  - {x: [0.38, -0.15, 0.58], v: 0.04, f: 0.0}
  - {x: [0.38, -0.15, 0.45], v: 0.03, f: 3.0}
  - {x: [0.55, -0.15, 0.50], v: 0.04, f: 4.0}
  - {x: [0.68, -0.15, 0.53], v: 0.03, f: 3.5}
  - {x: [0.68, -0.15, 0.66], v: 0.05, f: 0.0}
  - {x: [0.38, -0.15, 0.58], v: 0.05, f: 0.0}
  - {x: [0.38, -0.15, 0.45], v: 0.03, f: 3.0}
  - {x: [0.55, -0.15, 0.50], v: 0.04, f: 4.0}
  - {x: [0.68, -0.15, 0.53], v: 0.03, f: 3.5}
  - {x: [0.68, -0.15, 0.66], v: 0.05, f: 0.0}
  - {x: [0.38, -0.15, 0.58], v: 0.05, f: 0.0}
  - {x: [0.38, -0.15, 0.45], v: 0.03, f: 3.0}
  - {x: [0.55, -0.15, 0.50], v: 0.04, f: 4.0}
  - {x: [0.68, -0.15, 0.53], v: 0.03, f: 3.5}
  - {x: [0.68, -0.15, 0.66], v: 0.05, f: 0.0}
  - {x: [0.50, -0.05, 0.78], v: 0.05, f: 0.0}
  - {x: [0.30, -0.15, 0.75], v: 0.05, f: 0.0}
