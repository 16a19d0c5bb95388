name: heel-file
description: >-
  Seated person with both feet up on a padded footstool, soles towards the robot. The robot takes
  hard skin off with a foot file: the right heel, the side of the right big toe, then the left heel.
frame:            # the seated person's own directions
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [-1, 0, 0]
landmarks:
  right heel: [0.70, -0.13, 0.45]
  right big toe: [0.71, -0.10, 0.70]
  left heel: [0.70, 0.13, 0.45]
  left big toe: [0.71, 0.10, 0.70]
waypoints:
  - {x: [0.30, -0.02, 0.75], v: 0.04, f: 0.0}    # 1 start, away from the feet
  - {x: [0.50, -0.10, 0.58], v: 0.04, f: 0.0}    # 2 approach
  - {x: [0.62, -0.13, 0.46], v: 0.03, f: 0.0}    # 3 touch in at the right heel
  - {x: [0.68, -0.13, 0.42], v: 0.025, f: 4.0}   # 4 file the right heel, up and down
  - {x: [0.68, -0.13, 0.47], v: 0.025, f: 4.0}   # 5
  - {x: [0.68, -0.13, 0.42], v: 0.025, f: 4.0}   # 6
  - {x: [0.68, -0.13, 0.47], v: 0.025, f: 4.0}   # 7
  - {x: [0.68, -0.13, 0.42], v: 0.025, f: 4.0}   # 8
  - {x: [0.69, -0.10, 0.68], v: 0.025, f: 3.0}   # 9 side of the right big toe
  - {x: [0.69, -0.09, 0.72], v: 0.025, f: 3.0}   # 10
  - {x: [0.69, -0.10, 0.68], v: 0.025, f: 3.0}   # 11
  - {x: [0.69, -0.09, 0.72], v: 0.025, f: 3.0}   # 12
  - {x: [0.62, -0.10, 0.70], v: 0.03, f: 0.0}    # 13 lift off the toe
  - {x: [0.62, 0.13, 0.47], v: 0.03, f: 0.0}     # 14 over to the left heel
  - {x: [0.68, 0.13, 0.42], v: 0.025, f: 4.0}    # 15 file the left heel
  - {x: [0.68, 0.13, 0.47], v: 0.025, f: 4.0}    # 16
  - {x: [0.68, 0.13, 0.42], v: 0.025, f: 4.0}    # 17
  - {x: [0.68, 0.13, 0.47], v: 0.025, f: 4.0}    # 18
  - {x: [0.68, 0.13, 0.42], v: 0.025, f: 4.0}    # 19
  - {x: [0.55, 0.08, 0.58], v: 0.04, f: 0.0}     # 20 retreat
  - {x: [0.30, -0.02, 0.75], v: 0.04, f: 0.0}    # 21 back to the start
