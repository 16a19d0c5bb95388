# cases/heldout11: held-back set, never tune on it (see README.md)
name: face-shave
description: >-
  Electric-razor shave of the right side of the face of a seated person facing the robot:
  a downward stroke over the right cheek to the jawline, a stroke along the right jaw to the
  chin, and a stroke from under the chin down the front of the neck, lifting off between strokes.
landmarks:
  nose: [0.63, 0.0, 1.23]
  mouth: [0.655, 0.0, 1.165]
  chin: [0.665, 0.0, 1.10]
  neck: [0.72, 0.0, 1.02]
  right cheek: [0.685, 0.06, 1.19]
  right jaw: [0.71, 0.065, 1.11]
  right ear: [0.78, 0.085, 1.20]
  left cheek: [0.685, -0.06, 1.19]
  left jaw: [0.71, -0.065, 1.11]
  left ear: [0.78, -0.085, 1.20]
waypoints:
  - {x: [0.35, 0.20, 1.05], v: 0.04, f: 0.0}     # 1 home
  - {x: [0.55, 0.12, 1.20], v: 0.04, f: 0.0}     # 2 approach, in front of the right cheek
  - {x: [0.675, 0.065, 1.205], v: 0.025, f: 2.5} # 3 razor on the upper right cheek
  - {x: [0.69, 0.07, 1.16], v: 0.02, f: 3.0}     # 4 down the cheek
  - {x: [0.70, 0.07, 1.115], v: 0.02, f: 3.0}    # 5 at the jawline
  - {x: [0.60, 0.10, 1.15], v: 0.04, f: 0.0}     # 6 lift off
  - {x: [0.74, 0.08, 1.13], v: 0.025, f: 3.0}    # 7 back of the right jaw
  - {x: [0.69, 0.04, 1.105], v: 0.02, f: 3.0}    # 8 along the jaw
  - {x: [0.67, 0.005, 1.095], v: 0.02, f: 3.0}   # 9 chin
  - {x: [0.56, 0.04, 1.10], v: 0.04, f: 0.0}     # 10 lift off
  - {x: [0.685, 0.01, 1.08], v: 0.025, f: 2.5}   # 11 under the chin
  - {x: [0.715, 0.01, 1.03], v: 0.02, f: 2.0}    # 12 down the front of the neck
  - {x: [0.60, 0.05, 1.02], v: 0.04, f: 0.0}     # 13 retreat
  - {x: [0.35, 0.20, 1.05], v: 0.04, f: 0.0}     # 14 home
