name: cool-cloth
description: >-
  Seated, facing the robot, the person has a cool damp cloth wiped gently across the forehead:
  from the left temple along the top of the forehead to the right temple, back along the bottom
  just above the eyebrows to the left temple, then the robot lifts away.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  forehead: [0.80, 0.00, 1.24]
  hairline: [0.81, 0.00, 1.30]
  left temple: [0.83, -0.065, 1.22]
  right temple: [0.83, 0.065, 1.22]
  left eyebrow: [0.79, -0.03, 1.205]
  right eyebrow: [0.79, 0.03, 1.205]
  nose: [0.77, 0.00, 1.16]
  left ear: [0.86, -0.08, 1.18]
  right ear: [0.86, 0.08, 1.18]
waypoints:
  # approach
  - {x: [0.35, 0.00, 1.10], v: 0.04, f: 0.0}
  - {x: [0.60, -0.03, 1.22], v: 0.04, f: 0.0}
  - {x: [0.69, -0.07, 1.24], v: 0.03, f: 0.0}
  # left temple, then along the top of the forehead
  - {x: [0.825, -0.062, 1.225], v: 0.02, f: 2.5}
  - {x: [0.805, -0.035, 1.265], v: 0.025, f: 3.0}
  - {x: [0.805, 0.00, 1.28], v: 0.025, f: 3.0}
  - {x: [0.805, 0.035, 1.265], v: 0.025, f: 3.0}
  # right temple, then back along the bottom, above the eyebrows
  - {x: [0.825, 0.062, 1.225], v: 0.02, f: 2.5}
  - {x: [0.79, 0.03, 1.22], v: 0.02, f: 2.5}
  - {x: [0.785, 0.00, 1.235], v: 0.025, f: 3.0}
  - {x: [0.79, -0.03, 1.22], v: 0.02, f: 2.5}
  - {x: [0.825, -0.062, 1.225], v: 0.02, f: 2.5}
  # lift away and retreat
  - {x: [0.69, -0.08, 1.22], v: 0.03, f: 0.0}
  - {x: [0.50, -0.05, 1.15], v: 0.04, f: 0.0}
  - {x: [0.35, 0.00, 1.10], v: 0.04, f: 0.0}
