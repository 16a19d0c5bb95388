name: triceps-massage
description: >-
  Seated person; massage the back of the right upper arm in three upward strokes from just above
  the elbow to just below the shoulder, lifting off between strokes; the robot works from behind.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right wrist: [0.40, 0.28, 0.76]
  right elbow: [0.62, 0.26, 0.82]
  right shoulder: [0.60, 0.20, 1.10]
  left wrist: [0.40, -0.28, 0.76]
  left elbow: [0.62, -0.26, 0.82]
  left shoulder: [0.60, -0.20, 1.10]
  neck: [0.62, 0.0, 1.24]
waypoints:
  - {x: [0.95, 0.40, 1.00], v: 0.05, f: 0.0}
  - {x: [0.74, 0.28, 0.88], v: 0.04, f: 0.0}
  - {x: [0.665, 0.26, 0.86], v: 0.03, f: 4.0}
  - {x: [0.665, 0.235, 0.95], v: 0.03, f: 5.0}
  - {x: [0.655, 0.205, 1.05], v: 0.03, f: 4.0}
  - {x: [0.75, 0.21, 1.06], v: 0.04, f: 0.0}
  - {x: [0.74, 0.28, 0.88], v: 0.04, f: 0.0}
  - {x: [0.665, 0.26, 0.86], v: 0.03, f: 4.0}
  - {x: [0.665, 0.235, 0.95], v: 0.03, f: 5.0}
  - {x: [0.655, 0.205, 1.05], v: 0.03, f: 4.0}
  - {x: [0.75, 0.21, 1.06], v: 0.04, f: 0.0}
  - {x: [0.74, 0.28, 0.88], v: 0.04, f: 0.0}
  - {x: [0.665, 0.26, 0.86], v: 0.03, f: 4.0}
  - {x: [0.665, 0.235, 0.95], v: 0.03, f: 5.0}
  - {x: [0.655, 0.205, 1.05], v: 0.03, f: 4.0}
  - {x: [0.75, 0.21, 1.06], v: 0.04, f: 0.0}
  - {x: [0.90, 0.35, 1.10], v: 0.05, f: 0.0}
  - {x: [0.95, 0.40, 1.00], v: 0.05, f: 0.0}
