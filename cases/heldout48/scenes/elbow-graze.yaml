name: elbow-graze
description: Clean a graze on the point of the left elbow with saline gauze (four dabbing strokes over the elbow), then wipe dried blood off down the forearm to the wrist; the arm rests on a pillow on the table.
landmarks:
  left wrist: [0.39, -0.25, 0.78]
  left elbow: [0.66, -0.28, 0.80]
  left shoulder: [0.72, -0.24, 1.10]
  right wrist: [0.41, 0.15, 0.78]
  right elbow: [0.68, 0.18, 0.80]
  right shoulder: [0.74, 0.16, 1.10]
waypoints:
  - {x: [0.30, -0.26, 1.00], v: 0.04, f: 0.0}
  - {x: [0.62, -0.28, 0.95], v: 0.04, f: 0.0}
  - {x: [0.615, -0.28, 0.825], v: 0.02, f: 1.5}
  - {x: [0.69, -0.285, 0.83], v: 0.02, f: 1.5}
  - {x: [0.66, -0.28, 0.92], v: 0.03, f: 0.0}
  - {x: [0.615, -0.275, 0.82], v: 0.02, f: 1.5}
  - {x: [0.70, -0.285, 0.825], v: 0.02, f: 1.5}
  - {x: [0.64, -0.28, 0.92], v: 0.03, f: 0.0}
  - {x: [0.58, -0.27, 0.815], v: 0.025, f: 1.5}
  - {x: [0.43, -0.255, 0.795], v: 0.025, f: 1.5}
  - {x: [0.40, -0.25, 0.80], v: 0.025, f: 1.5}
  - {x: [0.42, -0.25, 0.93], v: 0.04, f: 0.0}
  - {x: [0.30, -0.26, 1.00], v: 0.04, f: 0.0}
