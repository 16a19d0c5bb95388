name: neck-shoulder-rub
description: Rub a stiff neck and shoulders from behind a seated person, left shoulder to neck to right shoulder, then both shoulder blades.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [1, 0, 0]
landmarks:
  back of neck: [0.60, 0.00, 1.30]
  left shoulder: [0.62, 0.20, 1.22]
  right shoulder: [0.62, -0.20, 1.22]
  left shoulder blade: [0.60, 0.12, 1.08]
  right shoulder blade: [0.60, -0.12, 1.08]
waypoints:
- {x: [0.30, 0.00, 1.30], v: 0.04, f: 0.0}
- {x: [0.50, 0.20, 1.30], v: 0.04, f: 0.0}
- {x: [0.60, 0.20, 1.22], v: 0.03, f: 4.0}
- {x: [0.60, 0.16, 1.22], v: 0.03, f: 4.0}
- {x: [0.60, 0.20, 1.22], v: 0.03, f: 4.0}
- {x: [0.58, 0.00, 1.30], v: 0.03, f: 3.0}
- {x: [0.58, 0.00, 1.26], v: 0.03, f: 3.0}
- {x: [0.60, -0.20, 1.22], v: 0.03, f: 4.0}
- {x: [0.60, -0.16, 1.22], v: 0.03, f: 4.0}
- {x: [0.60, -0.20, 1.22], v: 0.03, f: 4.0}
- {x: [0.58, -0.12, 1.08], v: 0.03, f: 4.0}
- {x: [0.58, 0.12, 1.08], v: 0.03, f: 4.0}
- {x: [0.45, 0.00, 1.15], v: 0.04, f: 0.0}
- {x: [0.30, 0.00, 1.30], v: 0.04, f: 0.0}
