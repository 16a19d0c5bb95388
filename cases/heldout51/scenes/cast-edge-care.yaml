name: cast-edge-care
description: >-
  Clean and soothe the skin at both ends of a below-elbow cast on the left forearm, which rests
  on a pillow on the table in front of the person: first round the knuckles and the base of the
  thumb, then round the elbow crease, then back to the start.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  left fingers: [0.38, -0.25, 0.77]
  left hand: [0.47, -0.25, 0.78]
  left thumb: [0.49, -0.18, 0.78]
  left elbow: [0.78, -0.27, 0.80]
  left upper arm: [0.90, -0.27, 0.92]
  left shoulder: [0.98, -0.24, 1.12]
  right hand: [0.50, 0.14, 0.76]
waypoints:
  - {x: [0.30, -0.10, 1.00], v: 0.05, f: 0.0}
  - {x: [0.44, -0.22, 0.91], v: 0.04, f: 0.0}
  - {x: [0.44, -0.24, 0.80], v: 0.03, f: 2.0}
  - {x: [0.50, -0.25, 0.80], v: 0.02, f: 2.0}
  - {x: [0.50, -0.18, 0.80], v: 0.02, f: 1.5}
  - {x: [0.46, -0.18, 0.80], v: 0.02, f: 1.5}
  - {x: [0.48, -0.22, 0.92], v: 0.04, f: 0.0}
  - {x: [0.72, -0.27, 0.94], v: 0.04, f: 0.0}
  - {x: [0.72, -0.27, 0.83], v: 0.03, f: 2.5}
  - {x: [0.78, -0.30, 0.83], v: 0.02, f: 2.5}
  - {x: [0.81, -0.24, 0.83], v: 0.02, f: 2.5}
  - {x: [0.74, -0.23, 0.83], v: 0.02, f: 2.5}
  - {x: [0.74, -0.25, 0.96], v: 0.04, f: 0.0}
  - {x: [0.50, -0.15, 1.02], v: 0.05, f: 0.0}
  - {x: [0.30, -0.10, 1.00], v: 0.05, f: 0.0}
