# cases/heldout47: held-back set, never tune on it (see README.md)
name: liner-donning
description: >-
  Roll a silicone prosthetic liner onto a seated person's left below-knee residual limb, from the
  end of the stump up over the knee onto the thigh, then smooth it twice the same way to push out
  air, then move away.
landmarks:
  left stump: [0.40, 0.10, 0.37]
  left knee: [0.56, 0.10, 0.54]
  left thigh: [0.76, 0.10, 0.56]
  left hip: [1.00, 0.10, 0.60]
  right knee: [0.56, -0.16, 0.54]
waypoints:
  - {x: [0.20, 0.10, 0.62], v: 0.05, f: 0.0}
  - {x: [0.28, 0.10, 0.42], v: 0.04, f: 0.0}
  - {x: [0.38, 0.10, 0.35], v: 0.015, f: 6.0}
  - {x: [0.53, 0.10, 0.57], v: 0.015, f: 5.0}
  - {x: [0.72, 0.10, 0.61], v: 0.015, f: 4.0}
  - {x: [0.66, 0.10, 0.74], v: 0.04, f: 0.0}
  - {x: [0.28, 0.10, 0.42], v: 0.04, f: 0.0}
  - {x: [0.38, 0.10, 0.35], v: 0.03, f: 3.0}
  - {x: [0.53, 0.10, 0.57], v: 0.03, f: 3.0}
  - {x: [0.72, 0.10, 0.61], v: 0.03, f: 3.0}
  - {x: [0.66, 0.10, 0.74], v: 0.04, f: 0.0}
  - {x: [0.28, 0.10, 0.42], v: 0.04, f: 0.0}
  - {x: [0.38, 0.10, 0.35], v: 0.03, f: 3.0}
  - {x: [0.53, 0.10, 0.57], v: 0.03, f: 3.0}
  - {x: [0.72, 0.10, 0.61], v: 0.03, f: 3.0}
  - {x: [0.66, 0.10, 0.74], v: 0.04, f: 0.0}
  - {x: [0.40, 0.10, 0.75], v: 0.05, f: 0.0}
  - {x: [0.20, 0.10, 0.62], v: 0.05, f: 0.0}
