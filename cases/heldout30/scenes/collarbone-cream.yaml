name: collarbone-cream
description: Rub moisturiser along the left collarbone out to the top of the shoulder, twice, then the right, with the person sitting upright.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  chin: [0.76, 0.0, 1.42]
  neck: [0.80, 0.0, 1.33]
  chest: [0.79, 0.0, 1.15]
  left collarbone: [0.79, -0.09, 1.27]
  right collarbone: [0.79, 0.09, 1.27]
  left shoulder: [0.84, -0.20, 1.26]
  right shoulder: [0.84, 0.20, 1.26]
waypoints:
  - {x: [0.35, 0.0, 1.10], v: 0.04, f: 0.0}
  - {x: [0.62, -0.10, 1.30], v: 0.04, f: 0.0}
  - {x: [0.785, -0.065, 1.28], v: 0.03, f: 3.0}
  - {x: [0.83, -0.185, 1.275], v: 0.03, f: 3.0}
  - {x: [0.785, -0.065, 1.28], v: 0.03, f: 3.0}
  - {x: [0.83, -0.185, 1.275], v: 0.03, f: 3.0}
  - {x: [0.66, -0.15, 1.36], v: 0.04, f: 0.0}
  - {x: [0.66, 0.15, 1.36], v: 0.04, f: 0.0}
  - {x: [0.785, 0.065, 1.28], v: 0.03, f: 3.0}
  - {x: [0.83, 0.185, 1.275], v: 0.03, f: 3.0}
  - {x: [0.785, 0.065, 1.28], v: 0.03, f: 3.0}
  - {x: [0.83, 0.185, 1.275], v: 0.03, f: 3.0}
  - {x: [0.62, 0.10, 1.30], v: 0.04, f: 0.0}
  - {x: [0.35, 0.0, 1.10], v: 0.04, f: 0.0}
