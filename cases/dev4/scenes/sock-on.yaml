# cases/dev4: held-back set, never tune on it (see README.md)
name: sock-on
description: >-
  Help put a sock on the left foot resting on a footstool: ease it over the toes, along the
  foot, over the heel, up past the ankle onto the shin, smooth it once, then let go.
landmarks:
  left toes: [0.40, -0.12, 0.30]
  ball of the left foot: [0.46, -0.12, 0.27]
  top of the left foot: [0.54, -0.12, 0.35]
  left heel: [0.65, -0.12, 0.25]
  left ankle: [0.64, -0.12, 0.34]
  left shin: [0.68, -0.12, 0.48]
  left knee: [0.73, -0.12, 0.70]
  right ankle: [0.70, 0.14, 0.10]
waypoints:
  - {x: [0.25, -0.12, 0.45], v: 0.04, f: 0.0}
  - {x: [0.28, -0.12, 0.36], v: 0.04, f: 0.0}
  - {x: [0.41, -0.12, 0.315], v: 0.02, f: 2.0}
  - {x: [0.46, -0.12, 0.295], v: 0.02, f: 3.0}
  - {x: [0.54, -0.12, 0.37], v: 0.03, f: 4.0}
  - {x: [0.64, -0.12, 0.27], v: 0.02, f: 5.0}
  - {x: [0.645, -0.12, 0.36], v: 0.02, f: 4.0}
  - {x: [0.675, -0.12, 0.46], v: 0.03, f: 3.0}
  - {x: [0.65, -0.12, 0.37], v: 0.03, f: 3.0}
  - {x: [0.675, -0.12, 0.47], v: 0.03, f: 3.0}
  - {x: [0.60, -0.12, 0.56], v: 0.04, f: 0.0}
  - {x: [0.30, -0.12, 0.60], v: 0.04, f: 0.0}
