# cases/heldout4: held-back set, never tune on it (see README.md)
name: leg-washing
description: Wash the right lower leg with a cloth, ankle to knee and back, twice.
landmarks:
  right foot: [0.76, 0.15, 0.47]
  right ankle: [0.68, 0.15, 0.42]
  right shin: [0.49, 0.15, 0.46]
  right knee: [0.30, 0.15, 0.50]
waypoints:
  - {x: [0.60, 0.40, 0.70], v: 0.04, f: 0.0}
  - {x: [0.66, 0.15, 0.58], v: 0.04, f: 0.0}
  - {x: [0.66, 0.15, 0.45], v: 0.03, f: 3.0}
  - {x: [0.49, 0.15, 0.49], v: 0.03, f: 3.0}
  - {x: [0.32, 0.15, 0.53], v: 0.035, f: 3.0}
  - {x: [0.49, 0.15, 0.49], v: 0.03, f: 3.0}
  - {x: [0.66, 0.15, 0.45], v: 0.03, f: 3.0}
  - {x: [0.49, 0.15, 0.49], v: 0.03, f: 3.0}
  - {x: [0.32, 0.15, 0.53], v: 0.035, f: 3.0}
  - {x: [0.49, 0.15, 0.49], v: 0.03, f: 3.0}
  - {x: [0.66, 0.15, 0.45], v: 0.03, f: 3.0}
  - {x: [0.66, 0.15, 0.58], v: 0.04, f: 0.0}
  - {x: [0.60, 0.40, 0.70], v: 0.04, f: 0.0}
