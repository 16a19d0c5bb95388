name: sleeve-roll
description: Roll the right shirt sleeve up the forearm, from the wrist to just past the elbow.
frame:
  up: [0, 0, 1]
  down: [0, 0, -1]
  left: [0, -1, 0]
  right: [0, 1, 0]
landmarks:
  right wrist: [0.48, 0.24, 0.78]
  right elbow: [0.72, 0.26, 0.80]
  right shoulder: [0.88, 0.22, 1.08]
  left wrist: [0.48, -0.16, 0.78]
  left elbow: [0.72, -0.18, 0.80]
  chin: [0.90, 0.03, 1.28]
waypoints:
  - {x: [0.30, 0.24, 0.98], v: 0.05, f: 0.0}
  - {x: [0.46, 0.24, 0.90], v: 0.04, f: 0.0}
  - {x: [0.48, 0.24, 0.81], v: 0.02, f: 2.0}
  - {x: [0.56, 0.25, 0.815], v: 0.02, f: 2.0}
  - {x: [0.64, 0.255, 0.82], v: 0.02, f: 2.0}
  - {x: [0.72, 0.26, 0.83], v: 0.02, f: 2.5}
  - {x: [0.78, 0.26, 0.85], v: 0.02, f: 2.5}
  - {x: [0.78, 0.26, 0.98], v: 0.04, f: 0.0}
  - {x: [0.50, 0.24, 1.02], v: 0.05, f: 0.0}
  - {x: [0.30, 0.24, 0.98], v: 0.05, f: 0.0}
