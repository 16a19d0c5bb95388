# cases/heldout62: held-back set, never tune on it (see README.md)
name: calf-wrap-off
description: Unwind a compression wrap from the left lower leg resting on a footstool, from just below the knee down the calf to the ankle, then lift it clear of the foot.
landmarks:
  left knee: [0.76, -0.12, 0.50]
  left calf: [0.61, -0.12, 0.44]
  left ankle: [0.37, -0.12, 0.42]
  left foot: [0.25, -0.12, 0.52]
  right knee: [0.72, 0.18, 0.52]
  right ankle: [0.70, 0.20, 0.10]
waypoints:
  - {x: [0.30, 0.10, 0.80], v: 0.04, f: 0.0}
  - {x: [0.70, -0.04, 0.68], v: 0.04, f: 0.0}
  - {x: [0.73, -0.13, 0.55], v: 0.03, f: 2.0}
  - {x: [0.66, -0.18, 0.47], v: 0.03, f: 3.0}
  - {x: [0.61, -0.06, 0.49], v: 0.03, f: 3.0}
  - {x: [0.55, -0.18, 0.45], v: 0.03, f: 3.0}
  - {x: [0.42, -0.07, 0.45], v: 0.03, f: 2.5}
  - {x: [0.38, -0.18, 0.43], v: 0.03, f: 2.5}
  - {x: [0.34, -0.07, 0.45], v: 0.03, f: 2.0}
  - {x: [0.22, -0.04, 0.66], v: 0.04, f: 0.0}
  - {x: [0.30, 0.10, 0.80], v: 0.04, f: 0.0}
