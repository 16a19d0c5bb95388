name: popliteal-emollient
description: >-
  The person lies face down on a bed; rub eczema emollient into the crease behind the left knee,
  then behind the right knee, with strokes along the leg.
landmarks:
  back of the left knee: [0.60, -0.13, 0.66]
  back of the right knee: [0.60, 0.13, 0.66]
  left calf: [0.36, -0.13, 0.67]
  right calf: [0.36, 0.13, 0.67]
  left thigh: [0.86, -0.12, 0.67]
  right thigh: [0.86, 0.12, 0.67]
waypoints:
  - {x: [0.55, -0.45, 0.95], v: 0.035, f: 0.0}
  - {x: [0.65, -0.13, 0.80], v: 0.035, f: 0.0}
  - {x: [0.65, -0.13, 0.675], v: 0.025, f: 4.0}
  - {x: [0.54, -0.13, 0.675], v: 0.025, f: 4.0}
  - {x: [0.65, -0.13, 0.675], v: 0.025, f: 4.0}
  - {x: [0.54, -0.13, 0.675], v: 0.025, f: 4.0}
  - {x: [0.58, -0.13, 0.80], v: 0.035, f: 0.0}
  - {x: [0.65, 0.13, 0.80], v: 0.035, f: 0.0}
  - {x: [0.65, 0.13, 0.675], v: 0.025, f: 4.0}
  - {x: [0.54, 0.13, 0.675], v: 0.025, f: 4.0}
  - {x: [0.65, 0.13, 0.675], v: 0.025, f: 4.0}
  - {x: [0.54, 0.13, 0.675], v: 0.025, f: 4.0}
  - {x: [0.58, 0.13, 0.80], v: 0.035, f: 0.0}
  - {x: [0.55, -0.10, 0.95], v: 0.035, f: 0.0}
  - {x: [0.55, -0.45, 0.95], v: 0.035, f: 0.0}
