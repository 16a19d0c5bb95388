name: hearing-aids
description: Fit two receiver-in-canal hearing aids, right ear then left ear, for a seated person; each trip starts at the charger beside the chair, eases the dome into the ear canal and tucks the aid behind the ear.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right ear: [0.85, 0.075, 1.22]
  left ear: [0.85, -0.075, 1.22]
  right cheek: [0.76, 0.06, 1.17]
  left cheek: [0.76, -0.06, 1.17]
  nose: [0.72, 0.0, 1.21]
  chin: [0.74, 0.0, 1.1]
  right shoulder: [0.88, 0.2, 1.0]
  left shoulder: [0.88, -0.2, 1.0]
waypoints:
- {x: [0.45, 0.3, 1.0], v: 0.05, f: 0.0}
- {x: [0.62, 0.24, 1.15], v: 0.04, f: 0.0}
- {x: [0.77, 0.13, 1.19], v: 0.02, f: 0.0}
- {x: [0.84, 0.15, 1.23], v: 0.015, f: 0.0}
- {x: [0.85, 0.095, 1.222], v: 0.01, f: 0.8}
- {x: [0.85, 0.085, 1.22], v: 0.01, f: 1.5}
- {x: [0.875, 0.09, 1.265], v: 0.01, f: 0.5}
- {x: [0.86, 0.17, 1.29], v: 0.02, f: 0.0}
- {x: [0.62, 0.28, 1.12], v: 0.04, f: 0.0}
- {x: [0.45, 0.3, 1.0], v: 0.05, f: 0.0}
- {x: [0.5, -0.1, 0.98], v: 0.05, f: 0.0}
- {x: [0.7, -0.3, 1.1], v: 0.04, f: 0.0}
- {x: [0.87, -0.16, 1.24], v: 0.02, f: 0.0}
- {x: [0.85, -0.095, 1.222], v: 0.01, f: 0.8}
- {x: [0.85, -0.085, 1.22], v: 0.01, f: 1.5}
- {x: [0.875, -0.09, 1.265], v: 0.01, f: 0.5}
- {x: [0.86, -0.17, 1.29], v: 0.02, f: 0.0}
- {x: [0.65, -0.25, 1.1], v: 0.04, f: 0.0}
- {x: [0.45, 0.0, 1.0], v: 0.05, f: 0.0}
