name: skin-tear
description: Clean a long skin tear on the outside of the right upper arm of a seated person with two top-to-bottom swab strokes, then press and smooth a dressing over it.
landmarks:
  right shoulder: [0.78, 0.22, 1.12]
  right upper arm: [0.76, 0.25, 0.98]
  right elbow: [0.72, 0.26, 0.84]
  right wrist: [0.52, 0.28, 0.76]
  left shoulder: [0.78, -0.18, 1.12]
  left elbow: [0.72, -0.22, 0.84]
  chin: [0.80, 0.02, 1.30]
waypoints:
  - {x: [0.35, 0.10, 1.00], v: 0.05, f: 0.0}
  - {x: [0.60, 0.34, 1.12], v: 0.04, f: 0.0}
  - {x: [0.74, 0.28, 1.09], v: 0.02, f: 1.5}
  - {x: [0.73, 0.285, 0.98], v: 0.02, f: 1.5}
  - {x: [0.71, 0.29, 0.88], v: 0.02, f: 1.5}
  - {x: [0.62, 0.36, 0.96], v: 0.04, f: 0.0}
  - {x: [0.74, 0.28, 1.09], v: 0.02, f: 1.5}
  - {x: [0.73, 0.285, 0.98], v: 0.02, f: 1.5}
  - {x: [0.71, 0.29, 0.88], v: 0.02, f: 1.5}
  - {x: [0.62, 0.36, 0.96], v: 0.04, f: 0.0}
  - {x: [0.73, 0.285, 0.99], v: 0.015, f: 3.0}
  - {x: [0.735, 0.285, 1.05], v: 0.015, f: 3.0}
  - {x: [0.73, 0.285, 0.93], v: 0.015, f: 3.0}
  - {x: [0.60, 0.34, 1.00], v: 0.04, f: 0.0}
  - {x: [0.35, 0.10, 1.00], v: 0.05, f: 0.0}
