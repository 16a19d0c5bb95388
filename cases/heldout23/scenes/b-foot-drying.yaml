# cases/heldout23: held-back set, never tune on it (see README.md)
name: foot-drying
description: Pat both feet dry with a towel after a shower, from the toes up to the ankle, left foot then right foot; seated, feet on the floor.
landmarks:
  left toes: [0.41, -0.14, 0.03]
  left ankle: [0.62, -0.14, 0.11]
  right toes: [0.41, 0.14, 0.03]
  right ankle: [0.62, 0.14, 0.11]
waypoints:
  - {x: [0.25, 0.0, 0.45], v: 0.04, f: 0.0}
  - {x: [0.42, -0.14, 0.20], v: 0.04, f: 0.0}
  - {x: [0.42, -0.14, 0.07], v: 0.03, f: 2.5}
  - {x: [0.46, -0.13, 0.075], v: 0.03, f: 2.5}
  - {x: [0.59, -0.14, 0.155], v: 0.03, f: 2.5}
  - {x: [0.62, -0.17, 0.14], v: 0.03, f: 2.5}
  - {x: [0.45, -0.15, 0.075], v: 0.03, f: 2.5}
  - {x: [0.50, -0.04, 0.30], v: 0.04, f: 0.0}
  - {x: [0.42, 0.14, 0.20], v: 0.04, f: 0.0}
  - {x: [0.42, 0.14, 0.07], v: 0.03, f: 2.5}
  - {x: [0.46, 0.13, 0.075], v: 0.03, f: 2.5}
  - {x: [0.59, 0.14, 0.155], v: 0.03, f: 2.5}
  - {x: [0.62, 0.17, 0.14], v: 0.03, f: 2.5}
  - {x: [0.45, 0.15, 0.075], v: 0.03, f: 2.5}
  - {x: [0.46, 0.08, 0.32], v: 0.04, f: 0.0}
  - {x: [0.25, 0.0, 0.45], v: 0.04, f: 0.0}
