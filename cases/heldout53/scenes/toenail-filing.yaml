# cases/heldout53: held-back set, never tune on it (see README.md)
name: toenail-filing
description: File the big toenail and the little toenail of the right foot, then the big toenail of the left foot, of a person seated with both feet on a padded footstool.
landmarks:
  right big toe: [0.30, 0.13, 0.26]
  right little toe: [0.34, 0.21, 0.25]
  right ankle: [0.50, 0.16, 0.33]
  right knee: [0.58, 0.16, 0.55]
  left big toe: [0.30, -0.13, 0.26]
  left little toe: [0.34, -0.21, 0.25]
  left ankle: [0.50, -0.16, 0.33]
  left knee: [0.58, -0.16, 0.55]
waypoints:
  - {x: [0.10, 0.0, 0.45], v: 0.04, f: 0.0}
  - {x: [0.24, 0.13, 0.36], v: 0.04, f: 0.0}
  - {x: [0.295, 0.125, 0.27], v: 0.015, f: 1.5}
  - {x: [0.295, 0.145, 0.27], v: 0.015, f: 1.5}
  - {x: [0.295, 0.125, 0.27], v: 0.015, f: 1.5}
  - {x: [0.295, 0.145, 0.27], v: 0.015, f: 1.5}
  - {x: [0.30, 0.17, 0.31], v: 0.03, f: 0.0}
  - {x: [0.335, 0.205, 0.26], v: 0.015, f: 1.0}
  - {x: [0.335, 0.22, 0.26], v: 0.015, f: 1.0}
  - {x: [0.335, 0.205, 0.26], v: 0.015, f: 1.0}
  - {x: [0.26, 0.0, 0.38], v: 0.04, f: 0.0}
  - {x: [0.295, -0.125, 0.27], v: 0.015, f: 1.5}
  - {x: [0.295, -0.145, 0.27], v: 0.015, f: 1.5}
  - {x: [0.295, -0.125, 0.27], v: 0.015, f: 1.5}
  - {x: [0.295, -0.145, 0.27], v: 0.015, f: 1.5}
  - {x: [0.24, -0.13, 0.36], v: 0.04, f: 0.0}
  - {x: [0.10, 0.0, 0.45], v: 0.04, f: 0.0}
