# cases/heldout41: held-back set, never tune on it (see README.md)
name: jaw-swelling-drainage
description: Seated manual lymph drainage for swelling after dental surgery; light strokes along the right jawline from beside the chin to the jaw angle and in front of the ear, then down the side of the neck to the collarbone, three passes.
landmarks:
  chin: [0.70, 0.0, 1.15]
  mouth: [0.70, 0.0, 1.21]
  nose: [0.68, 0.0, 1.265]
  right cheek: [0.72, 0.055, 1.245]
  right jaw: [0.775, 0.065, 1.17]
  right ear: [0.805, 0.08, 1.25]
  neck: [0.81, 0.0, 1.075]
  right collarbone: [0.78, 0.12, 0.95]
  left jaw: [0.775, -0.065, 1.17]
  left ear: [0.805, -0.08, 1.25]
waypoints:
  - {x: [0.4, 0.25, 1.15], v: 0.03, f: 0.0}
  - {x: [0.63, 0.12, 1.17], v: 0.03, f: 0.0}
  - {x: [0.71, 0.045, 1.15], v: 0.02, f: 1.5}
  - {x: [0.765, 0.075, 1.165], v: 0.02, f: 1.5}
  - {x: [0.795, 0.085, 1.225], v: 0.02, f: 1.5}
  - {x: [0.81, 0.065, 1.07], v: 0.02, f: 1.5}
  - {x: [0.785, 0.11, 0.965], v: 0.02, f: 1.5}
  - {x: [0.7, 0.2, 1.0], v: 0.03, f: 0.0}
  - {x: [0.63, 0.12, 1.15], v: 0.03, f: 0.0}
  - {x: [0.71, 0.045, 1.15], v: 0.02, f: 1.5}
  - {x: [0.765, 0.075, 1.165], v: 0.02, f: 1.5}
  - {x: [0.795, 0.085, 1.225], v: 0.02, f: 1.5}
  - {x: [0.81, 0.065, 1.07], v: 0.02, f: 1.5}
  - {x: [0.785, 0.11, 0.965], v: 0.02, f: 1.5}
  - {x: [0.7, 0.2, 1.0], v: 0.03, f: 0.0}
  - {x: [0.63, 0.12, 1.15], v: 0.03, f: 0.0}
  - {x: [0.71, 0.045, 1.15], v: 0.02, f: 1.5}
  - {x: [0.765, 0.075, 1.165], v: 0.02, f: 1.5}
  - {x: [0.795, 0.085, 1.225], v: 0.02, f: 1.5}
  - {x: [0.81, 0.065, 1.07], v: 0.02, f: 1.5}
  - {x: [0.785, 0.11, 0.965], v: 0.02, f: 1.5}
  - {x: [0.7, 0.2, 1.0], v: 0.03, f: 0.0}
  - {x: [0.55, 0.24, 1.1], v: 0.03, f: 0.0}
  - {x: [0.4, 0.25, 1.15], v: 0.03, f: 0.0}
