name: radial-pulse
description: >-
  Seated at a table, left forearm resting palm-up on a cushion: a fingertip pulse sensor is
  placed on the thumb side of the inner left wrist and drawn slightly along the artery, lifted,
  then placed in the crook of the left elbow, then taken away.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  left hand: [0.36, -0.27, 0.74]
  left wrist: [0.46, -0.28, 0.74]
  left elbow: [0.71, -0.26, 0.76]
  left shoulder: [0.88, -0.22, 1.05]
  right wrist: [0.47, 0.14, 0.74]
  right hand: [0.37, 0.15, 0.74]
waypoints:
  - {x: [0.25, -0.25, 0.95], v: 0.04, f: 0.0}
  - {x: [0.46, -0.30, 0.88], v: 0.04, f: 0.0}
  - {x: [0.46, -0.30, 0.765], v: 0.02, f: 1.5}
  - {x: [0.47, -0.30, 0.765], v: 0.02, f: 2.0}
  - {x: [0.48, -0.30, 0.766], v: 0.02, f: 2.0}
  - {x: [0.50, -0.29, 0.87], v: 0.04, f: 0.0}
  - {x: [0.70, -0.26, 0.88], v: 0.04, f: 0.0}
  - {x: [0.70, -0.26, 0.79], v: 0.02, f: 2.0}
  - {x: [0.71, -0.26, 0.79], v: 0.02, f: 2.5}
  - {x: [0.70, -0.25, 0.90], v: 0.04, f: 0.0}
  - {x: [0.45, -0.20, 1.00], v: 0.04, f: 0.0}
  - {x: [0.25, -0.25, 0.95], v: 0.04, f: 0.0}
