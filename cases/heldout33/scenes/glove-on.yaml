name: glove-on
description: Ease a winter glove onto the right hand from the fingertips to the wrist, pull the cuff over the forearm, then smooth the fingers and the thumb.
landmarks:
  right fingertips: [0.40, 0.14, 0.76]
  right knuckles: [0.49, 0.14, 0.775]
  right thumb: [0.47, 0.075, 0.77]
  right wrist: [0.58, 0.14, 0.78]
  right forearm: [0.72, 0.135, 0.79]
  right elbow: [0.86, 0.13, 0.80]
  left hand: [0.50, -0.22, 0.74]
  mouth: [0.86, -0.04, 1.22]
waypoints:
  - {x: [0.22, 0.14, 0.92], v: 0.05, f: 0.0}
  - {x: [0.31, 0.14, 0.82], v: 0.04, f: 0.0}
  - {x: [0.40, 0.14, 0.785], v: 0.02, f: 2.0}
  - {x: [0.49, 0.14, 0.80], v: 0.02, f: 3.0}
  - {x: [0.58, 0.14, 0.805], v: 0.02, f: 3.0}
  - {x: [0.71, 0.14, 0.815], v: 0.02, f: 3.0}
  - {x: [0.68, 0.14, 0.95], v: 0.04, f: 0.0}
  - {x: [0.40, 0.10, 0.92], v: 0.05, f: 0.0}
  - {x: [0.40, 0.14, 0.785], v: 0.02, f: 4.0}
  - {x: [0.49, 0.14, 0.795], v: 0.02, f: 4.0}
  - {x: [0.47, 0.08, 0.79], v: 0.02, f: 3.0}
  - {x: [0.47, 0.05, 0.92], v: 0.04, f: 0.0}
  - {x: [0.30, 0.05, 0.95], v: 0.05, f: 0.0}
