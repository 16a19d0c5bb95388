# cases/heldout62: held-back set, never tune on it (see README.md)
name: sling-strap
description: Adjust a right-arm sling on a seated person - smooth the strap pad over the right shoulder toward the back of the neck, then seat the cuff under the right wrist and tuck the elbow into the pocket, twice.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
landmarks:
  right hand: [0.45, -0.15, 1.09]
  right wrist: [0.50, -0.06, 1.06]
  right elbow: [0.62, 0.16, 0.98]
  right shoulder: [0.70, 0.20, 1.28]
  back of the neck: [0.78, 0.02, 1.42]
  left shoulder: [0.70, -0.20, 1.28]
  left hand: [0.48, -0.26, 0.80]
waypoints:
  - {x: [0.30, 0.05, 1.20], v: 0.04, f: 0.0}
  - {x: [0.58, 0.22, 1.42], v: 0.04, f: 0.0}
  - {x: [0.68, 0.20, 1.31], v: 0.03, f: 3.0}
  - {x: [0.75, 0.06, 1.39], v: 0.03, f: 2.0}
  - {x: [0.55, 0.16, 1.52], v: 0.04, f: 0.0}
  - {x: [0.40, -0.02, 1.00], v: 0.04, f: 0.0}
  - {x: [0.51, -0.05, 1.03], v: 0.03, f: 4.0}
  - {x: [0.61, 0.14, 0.96], v: 0.03, f: 3.0}
  - {x: [0.46, 0.20, 0.88], v: 0.04, f: 0.0}
  - {x: [0.58, 0.22, 1.42], v: 0.04, f: 0.0}
  - {x: [0.68, 0.20, 1.31], v: 0.03, f: 3.0}
  - {x: [0.75, 0.06, 1.39], v: 0.03, f: 2.0}
  - {x: [0.55, 0.16, 1.52], v: 0.04, f: 0.0}
  - {x: [0.40, -0.02, 1.00], v: 0.04, f: 0.0}
  - {x: [0.51, -0.05, 1.03], v: 0.03, f: 4.0}
  - {x: [0.61, 0.14, 0.96], v: 0.03, f: 3.0}
  - {x: [0.46, 0.20, 0.88], v: 0.04, f: 0.0}
  - {x: [0.30, 0.05, 1.20], v: 0.04, f: 0.0}
