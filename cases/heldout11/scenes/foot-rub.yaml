# cases/heldout11: held-back set, never tune on it (see README.md)
name: foot-rub
description: >-
  Massage of the left foot of a person seated with both feet on a low stool, facing the robot:
  two firm strokes from the toes over the top of the foot to the ankle, the second carried on
  up the front of the shin, lifting off between strokes.
frame:                      # the seated person's own directions
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  left toes: [0.50, -0.13, 0.34]
  left foot: [0.60, -0.12, 0.37]
  left ankle: [0.70, -0.11, 0.39]
  left shin: [0.71, -0.11, 0.52]
  left knee: [0.72, -0.11, 0.78]
  right toes: [0.50, 0.13, 0.34]
  right foot: [0.60, 0.12, 0.37]
  right ankle: [0.70, 0.11, 0.39]
  right knee: [0.72, 0.11, 0.78]
waypoints:
  - {x: [0.35, -0.05, 0.60], v: 0.04, f: 0.0}    # 1 home
  - {x: [0.48, -0.13, 0.46], v: 0.04, f: 0.0}    # 2 approach, above the toes
  - {x: [0.50, -0.13, 0.36], v: 0.025, f: 5.0}   # 3 hands on the toes
  - {x: [0.60, -0.12, 0.39], v: 0.025, f: 7.0}   # 4 over the top of the foot
  - {x: [0.69, -0.11, 0.41], v: 0.025, f: 6.0}   # 5 ankle
  - {x: [0.58, -0.12, 0.50], v: 0.04, f: 0.0}    # 6 lift off
  - {x: [0.51, -0.13, 0.36], v: 0.025, f: 5.0}   # 7 toes again
  - {x: [0.61, -0.12, 0.39], v: 0.025, f: 7.0}   # 8 top of the foot
  - {x: [0.695, -0.11, 0.41], v: 0.025, f: 6.0}  # 9 ankle
  - {x: [0.705, -0.11, 0.47], v: 0.03, f: 5.0}   # 10 just above the ankle
  - {x: [0.71, -0.11, 0.54], v: 0.03, f: 5.0}    # 11 up the shin
  - {x: [0.60, -0.10, 0.60], v: 0.04, f: 0.0}    # 12 retreat
  - {x: [0.35, -0.05, 0.60], v: 0.04, f: 0.0}    # 13 home
