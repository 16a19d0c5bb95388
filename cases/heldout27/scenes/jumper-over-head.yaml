name: jumper-over-head
description: Help a seated person into a pullover jumper, easing the neck opening over the head and smoothing it down over the shoulders and chest to the waist.
landmarks:
  head: [0.80, 0.0, 1.50]
  left shoulder: [0.80, -0.20, 1.22]
  right shoulder: [0.80, 0.20, 1.22]
  chest: [0.72, 0.0, 1.07]
  waist: [0.70, 0.0, 0.80]
waypoints:
  - {x: [0.40, 0.0, 1.70], v: 0.04, f: 0.0}
  - {x: [0.65, 0.0, 1.70], v: 0.04, f: 0.0}
  - {x: [0.78, 0.0, 1.53], v: 0.02, f: 1.0}
  - {x: [0.75, 0.0, 1.39], v: 0.03, f: 1.0}
  - {x: [0.78, 0.0, 1.28], v: 0.03, f: 1.5}
  - {x: [0.80, -0.18, 1.24], v: 0.03, f: 2.0}
  - {x: [0.80, 0.18, 1.24], v: 0.03, f: 2.0}
  - {x: [0.70, 0.0, 1.08], v: 0.03, f: 2.0}
  - {x: [0.69, 0.0, 0.95], v: 0.03, f: 2.0}
  - {x: [0.68, 0.0, 0.82], v: 0.03, f: 2.0}
  - {x: [0.50, 0.0, 0.85], v: 0.04, f: 0.0}
  - {x: [0.35, 0.0, 1.10], v: 0.04, f: 0.0}
