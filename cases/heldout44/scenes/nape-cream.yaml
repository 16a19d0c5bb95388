name: nape-cream
description: >-
  Seated person, robot standing behind: rub soothing cream into the back of the neck in two
  downward strokes from the hairline, then down each side of the neck onto the top of the shoulder.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [1, 0, 0]
landmarks:
  hairline: [0.62, 0.0, 1.30]
  back of the neck: [0.62, 0.0, 1.21]
  base of the neck: [0.63, 0.0, 1.12]
  left side of the neck: [0.67, 0.065, 1.20]
  right side of the neck: [0.67, -0.065, 1.20]
  left ear: [0.70, 0.08, 1.29]
  right ear: [0.70, -0.08, 1.29]
  left shoulder: [0.66, 0.21, 1.07]
  right shoulder: [0.66, -0.21, 1.07]
waypoints:
- {x: [0.25, 0.0, 1.26], v: 0.04, f: 0.0}
- {x: [0.50, 0.0, 1.32], v: 0.04, f: 0.0}
- {x: [0.60, 0.0, 1.30], v: 0.025, f: 2.5}
- {x: [0.60, 0.0, 1.21], v: 0.025, f: 3.0}
- {x: [0.61, 0.0, 1.12], v: 0.025, f: 3.0}
- {x: [0.50, 0.0, 1.22], v: 0.04, f: 0.0}
- {x: [0.60, 0.0, 1.30], v: 0.025, f: 2.5}
- {x: [0.60, 0.0, 1.21], v: 0.025, f: 3.0}
- {x: [0.61, 0.0, 1.12], v: 0.025, f: 3.0}
- {x: [0.52, 0.13, 1.26], v: 0.04, f: 0.0}
- {x: [0.65, 0.065, 1.22], v: 0.025, f: 2.5}
- {x: [0.645, 0.19, 1.095], v: 0.025, f: 3.0}
- {x: [0.52, 0.19, 1.20], v: 0.04, f: 0.0}
- {x: [0.52, -0.13, 1.26], v: 0.04, f: 0.0}
- {x: [0.65, -0.065, 1.22], v: 0.025, f: 2.5}
- {x: [0.645, -0.19, 1.095], v: 0.025, f: 3.0}
- {x: [0.52, -0.19, 1.20], v: 0.04, f: 0.0}
- {x: [0.25, 0.0, 1.26], v: 0.04, f: 0.0}
