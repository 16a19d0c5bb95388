name: thumb-splint
description: >-
  Fit a forearm-based thumb splint on the seated person's right hand, resting palm down on a
  table: press the moulded shell round the base of the thumb, smooth the strap over the wrist
  and fasten the forearm strap, two passes, then withdraw.
frame:                      # the seated person faces the robot (-x); their left is -y
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  right thumb: [0.43, 0.15, 0.79]
  right wrist: [0.53, 0.20, 0.78]
  right forearm: [0.67, 0.21, 0.78]
  right elbow: [0.82, 0.22, 0.79]
  left wrist: [0.53, -0.20, 0.78]
  left elbow: [0.82, -0.22, 0.79]
  right shoulder: [0.98, 0.20, 1.12]
waypoints:
  - {x: [0.30, 0.10, 1.00], v: 0.05, f: 0.0}
  - {x: [0.43, 0.15, 0.93], v: 0.04, f: 0.0}
  - {x: [0.43, 0.15, 0.81], v: 0.02, f: 4.0}
  - {x: [0.45, 0.16, 0.81], v: 0.02, f: 4.0}
  - {x: [0.53, 0.20, 0.80], v: 0.025, f: 3.0}
  - {x: [0.67, 0.21, 0.80], v: 0.03, f: 2.5}
  - {x: [0.67, 0.21, 0.93], v: 0.04, f: 0.0}
  - {x: [0.43, 0.15, 0.93], v: 0.04, f: 0.0}
  - {x: [0.43, 0.15, 0.81], v: 0.02, f: 4.0}
  - {x: [0.45, 0.16, 0.81], v: 0.02, f: 4.0}
  - {x: [0.53, 0.20, 0.80], v: 0.025, f: 3.0}
  - {x: [0.67, 0.21, 0.80], v: 0.03, f: 2.5}
  - {x: [0.67, 0.21, 0.94], v: 0.04, f: 0.0}
  - {x: [0.50, 0.10, 1.02], v: 0.05, f: 0.0}
  - {x: [0.30, 0.10, 1.00], v: 0.05, f: 0.0}
