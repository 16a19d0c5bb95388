name: compression-stocking
description: >-
  Dressing, person seated with the right leg up on a footstool: ease a compression stocking
  from the top of the right foot over the ankle to mid-shin, lift off, then smooth it from the
  ankle up past the shin to just below the right knee.
landmarks:
  right foot: [0.27, 0.12, 0.58]
  right ankle: [0.36, 0.12, 0.40]
  right shin: [0.55, 0.12, 0.44]
  right knee: [0.75, 0.12, 0.48]
  left ankle: [0.36, -0.14, 0.40]
  left knee: [0.75, -0.14, 0.48]
waypoints:
  - {x: [0.10, 0.12, 0.85], v: 0.04, f: 0.0}
  - {x: [0.20, 0.12, 0.78], v: 0.04, f: 0.0}
  - {x: [0.27, 0.12, 0.63], v: 0.03, f: 3.0}
  - {x: [0.37, 0.12, 0.45], v: 0.03, f: 5.0}
  - {x: [0.55, 0.12, 0.49], v: 0.03, f: 5.0}
  - {x: [0.55, 0.12, 0.60], v: 0.04, f: 0.0}
  - {x: [0.40, 0.12, 0.60], v: 0.04, f: 0.0}
  - {x: [0.38, 0.12, 0.45], v: 0.03, f: 4.0}
  - {x: [0.56, 0.12, 0.49], v: 0.03, f: 5.0}
  - {x: [0.74, 0.12, 0.53], v: 0.03, f: 5.0}
  - {x: [0.74, 0.12, 0.66], v: 0.04, f: 0.0}
  - {x: [0.40, 0.12, 0.85], v: 0.04, f: 0.0}
  - {x: [0.10, 0.12, 0.85], v: 0.04, f: 0.0}
