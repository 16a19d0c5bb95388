name: carpal-wrist-rub
description: Seated, forearms resting palm-up on a cushion; short massage strokes over the inner left wrist, then the inner right wrist (carpal tunnel relief).
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  left hand: [0.44, -0.18, 0.76]
  left wrist: [0.54, -0.18, 0.76]
  left elbow: [0.80, -0.20, 0.78]
  right hand: [0.44, 0.18, 0.76]
  right wrist: [0.54, 0.18, 0.76]
  right elbow: [0.80, 0.20, 0.78]
  left shoulder: [0.95, -0.20, 1.05]
  right shoulder: [0.95, 0.20, 1.05]
waypoints:
  - {x: [0.30, 0.00, 1.00], v: 0.04, f: 0.0}
  - {x: [0.50, -0.18, 0.92], v: 0.04, f: 0.0}
  - {x: [0.52, -0.18, 0.79], v: 0.025, f: 4.0}
  - {x: [0.58, -0.18, 0.79], v: 0.025, f: 4.0}
  - {x: [0.52, -0.18, 0.79], v: 0.025, f: 4.0}
  - {x: [0.58, -0.18, 0.79], v: 0.025, f: 4.0}
  - {x: [0.54, -0.18, 0.92], v: 0.04, f: 0.0}
  - {x: [0.54, 0.18, 0.92], v: 0.04, f: 0.0}
  - {x: [0.52, 0.18, 0.79], v: 0.025, f: 4.0}
  - {x: [0.58, 0.18, 0.79], v: 0.025, f: 4.0}
  - {x: [0.52, 0.18, 0.79], v: 0.025, f: 4.0}
  - {x: [0.58, 0.18, 0.79], v: 0.025, f: 4.0}
  - {x: [0.54, 0.18, 0.92], v: 0.04, f: 0.0}
  - {x: [0.40, 0.08, 0.98], v: 0.04, f: 0.0}
  - {x: [0.30, 0.00, 1.00], v: 0.04, f: 0.0}
