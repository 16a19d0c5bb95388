name: knee-brace
description: >-
  Seated person, left knee bent, a hinged knee brace already slipped on. The robot presses the
  lower strap closed round the shin, smooths the brace over the kneecap, then presses the upper
  strap closed round the thigh.
landmarks:
  left ankle: [0.49, 0.10, 0.06]
  left shin: [0.50, 0.10, 0.30]
  left knee: [0.47, 0.10, 0.52]
  left thigh: [0.26, 0.10, 0.61]
  right knee: [0.47, -0.15, 0.52]
waypoints:
  - {x: [0.80, 0.30, 0.55], v: 0.04, f: 0.0}     # 1 start
  - {x: [0.66, 0.18, 0.36], v: 0.04, f: 0.0}     # 2 approach
  - {x: [0.57, 0.10, 0.31], v: 0.03, f: 0.0}     # 3 touch in at the lower strap
  - {x: [0.51, 0.07, 0.30], v: 0.025, f: 4.0}    # 4 press the lower strap closed, to and fro
  - {x: [0.51, 0.13, 0.30], v: 0.025, f: 4.0}    # 5
  - {x: [0.51, 0.07, 0.30], v: 0.025, f: 4.0}    # 6
  - {x: [0.51, 0.13, 0.30], v: 0.025, f: 4.0}    # 7
  - {x: [0.50, 0.08, 0.53], v: 0.025, f: 3.0}    # 8 smooth the brace over the kneecap
  - {x: [0.50, 0.12, 0.55], v: 0.025, f: 3.0}    # 9
  - {x: [0.50, 0.08, 0.53], v: 0.025, f: 3.0}    # 10
  - {x: [0.27, 0.07, 0.63], v: 0.025, f: 4.0}    # 11 press the upper strap closed
  - {x: [0.27, 0.13, 0.63], v: 0.025, f: 4.0}    # 12
  - {x: [0.27, 0.07, 0.63], v: 0.025, f: 4.0}    # 13
  - {x: [0.27, 0.13, 0.63], v: 0.025, f: 4.0}    # 14
  - {x: [0.36, 0.24, 0.76], v: 0.04, f: 0.0}     # 15 lift off and retreat
  - {x: [0.60, 0.32, 0.76], v: 0.04, f: 0.0}     # 16
  - {x: [0.80, 0.30, 0.55], v: 0.04, f: 0.0}     # 17 back to the start
