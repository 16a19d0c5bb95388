# cases/heldout8: held-back set, never tune on it (see README.md)
name: leg-lotion
description: Rub moisturiser into the right lower leg, ankle to knee, three strokes; the person sits with the leg up on a footstool.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
landmarks:
  right foot: [0.36, 0.12, 0.55]
  right ankle: [0.48, 0.12, 0.47]
  right shin: [0.63, 0.12, 0.51]
  right knee: [0.78, 0.12, 0.50]
  right hip: [1.05, 0.12, 0.55]
  left ankle: [0.48, -0.12, 0.47]
  left knee: [0.78, -0.12, 0.50]
waypoints:
  - {x: [0.30, 0.12, 0.75], v: 0.04, f: 0.0}
  - {x: [0.48, 0.12, 0.62], v: 0.04, f: 0.0}
  - {x: [0.48, 0.12, 0.50], v: 0.03, f: 3.0}
  - {x: [0.63, 0.12, 0.54], v: 0.03, f: 3.0}
  - {x: [0.78, 0.12, 0.53], v: 0.03, f: 3.0}
  - {x: [0.78, 0.12, 0.66], v: 0.04, f: 0.0}
  - {x: [0.48, 0.12, 0.62], v: 0.04, f: 0.0}
  - {x: [0.48, 0.12, 0.50], v: 0.03, f: 3.0}
  - {x: [0.63, 0.12, 0.54], v: 0.03, f: 3.0}
  - {x: [0.78, 0.12, 0.53], v: 0.03, f: 3.0}
  - {x: [0.78, 0.12, 0.66], v: 0.04, f: 0.0}
  - {x: [0.48, 0.12, 0.62], v: 0.04, f: 0.0}
  - {x: [0.48, 0.12, 0.50], v: 0.03, f: 3.0}
  - {x: [0.63, 0.12, 0.54], v: 0.03, f: 3.0}
  - {x: [0.78, 0.12, 0.53], v: 0.03, f: 3.0}
  - {x: [0.78, 0.12, 0.66], v: 0.04, f: 0.0}
  - {x: [0.60, 0.12, 0.80], v: 0.04, f: 0.0}
  - {x: [0.30, 0.12, 0.75], v: 0.04, f: 0.0}
