# cases/heldout19: held-back set, never tune on it (see README.md)
name: shampoo
description: Seated at a basin; massage shampoo into the scalp from the hairline over the top to the back, then around the ears.
landmarks:
  forehead: [0.57, 0.0, 1.28]
  top of the head: [0.66, 0.0, 1.36]
  back of the head: [0.75, 0.0, 1.28]
  left ear: [0.66, -0.085, 1.24]
  right ear: [0.66, 0.085, 1.24]
waypoints:
  - {x: [0.35, 0.0, 1.40], v: 0.04, f: 0.0}
  - {x: [0.40, 0.0, 1.46], v: 0.04, f: 0.0}
  - {x: [0.56, 0.0, 1.30], v: 0.02, f: 2.0}
  - {x: [0.66, 0.0, 1.375], v: 0.02, f: 2.5}
  - {x: [0.765, 0.0, 1.29], v: 0.02, f: 2.5}
  - {x: [0.67, -0.10, 1.25], v: 0.02, f: 1.5}
  - {x: [0.66, 0.0, 1.375], v: 0.02, f: 2.5}
  - {x: [0.67, 0.10, 1.25], v: 0.02, f: 1.5}
  - {x: [0.50, 0.28, 1.42], v: 0.04, f: 0.0}
  - {x: [0.35, 0.0, 1.40], v: 0.04, f: 0.0}
