# cases/heldout41: held-back set, never tune on it (see README.md)
name: upper-arm-wash
description: Bed-bath while sitting up in bed; wash the front of the left upper arm from the elbow crease up to the front of the shoulder, three strips.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  left wrist: [0.55, -0.17, 0.80]
  left elbow: [0.80, -0.245, 0.82]
  left upper arm: [0.80, -0.24, 0.965]
  left shoulder: [0.81, -0.20, 1.11]
  right shoulder: [0.81, 0.20, 1.11]
  right elbow: [0.80, 0.245, 0.82]
  chin: [0.74, 0.0, 1.24]
waypoints:
  - {x: [0.40, -0.40, 1.00], v: 0.045, f: 0.0}
  - {x: [0.66, -0.30, 0.86], v: 0.045, f: 0.0}
  - {x: [0.755, -0.25, 0.83], v: 0.03, f: 4.0}
  - {x: [0.755, -0.25, 0.965], v: 0.03, f: 4.0}
  - {x: [0.765, -0.22, 1.09], v: 0.03, f: 4.0}
  - {x: [0.68, -0.26, 1.10], v: 0.045, f: 0.0}
  - {x: [0.68, -0.29, 0.86], v: 0.045, f: 0.0}
  - {x: [0.755, -0.27, 0.83], v: 0.03, f: 4.0}
  - {x: [0.755, -0.275, 0.965], v: 0.03, f: 4.0}
  - {x: [0.765, -0.245, 1.09], v: 0.03, f: 4.0}
  - {x: [0.68, -0.28, 1.10], v: 0.045, f: 0.0}
  - {x: [0.68, -0.23, 0.86], v: 0.045, f: 0.0}
  - {x: [0.755, -0.225, 0.83], v: 0.03, f: 4.0}
  - {x: [0.755, -0.215, 0.965], v: 0.03, f: 4.0}
  - {x: [0.765, -0.19, 1.09], v: 0.03, f: 4.0}
  - {x: [0.68, -0.20, 1.12], v: 0.045, f: 0.0}
  - {x: [0.55, -0.32, 1.08], v: 0.045, f: 0.0}
  - {x: [0.40, -0.40, 1.00], v: 0.045, f: 0.0}
