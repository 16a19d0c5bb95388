name: upper-back
description: Rub a seated person's upper back, over both shoulder blades and up to the neck, then down to the small of the back.
landmarks:
  left shoulder blade: [0.80, 0.12, 1.20]
  right shoulder blade: [0.80, -0.12, 1.20]
  nape of neck: [0.80, 0.00, 1.42]
  small of back: [0.80, 0.00, 0.90]
waypoints:
  - {x: [1.10, 0.30, 1.30], v: 0.04, f: 0.0}
  - {x: [0.86, 0.12, 1.22], v: 0.04, f: 0.0}
  - {x: [0.81, 0.12, 1.20], v: 0.03, f: 4.0}
  - {x: [0.81, 0.00, 1.40], v: 0.03, f: 3.0}
  - {x: [0.81, -0.12, 1.20], v: 0.03, f: 4.0}
  - {x: [0.81, 0.00, 1.05], v: 0.03, f: 4.0}
  - {x: [0.81, 0.00, 0.92], v: 0.03, f: 4.0}
  - {x: [0.88, 0.00, 0.95], v: 0.04, f: 0.0}
  - {x: [1.10, 0.30, 1.10], v: 0.04, f: 0.0}
