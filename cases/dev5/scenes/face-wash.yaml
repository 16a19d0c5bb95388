# cases/dev5: held-back set, never tune on it (see README.md)
name: face-wash
description: Wash a seated person's face with a warm flannel, forehead first, then round the eyes, cheeks, nose, mouth and chin.
frame:                      # the seated person faces the robot (-x); their left is -y
  up: [0, 0, 1]
  left: [0, -1, 0]
landmarks:
  forehead: [0.74, 0.0, 1.40]
  left eye: [0.745, -0.032, 1.335]
  right eye: [0.745, 0.032, 1.335]
  nose: [0.725, 0.0, 1.30]
  left cheek: [0.755, -0.05, 1.285]
  right cheek: [0.755, 0.05, 1.285]
  mouth: [0.74, 0.0, 1.255]
  chin: [0.75, 0.0, 1.21]
waypoints:
  - {x: [0.35, 0.0, 1.10], v: 0.04, f: 0.0}     # start, by the robot
  - {x: [0.62, 0.0, 1.37], v: 0.03, f: 0.0}     # coming up to the face
  - {x: [0.735, 0.045, 1.395], v: 0.02, f: 1.5}  # forehead, one side
  - {x: [0.735, -0.045, 1.395], v: 0.02, f: 1.5} # across to the other side
  - {x: [0.738, -0.02, 1.38], v: 0.02, f: 1.5}  # back toward the middle
  - {x: [0.742, -0.032, 1.338], v: 0.015, f: 0.5}  # over one closed eye, lightly
  - {x: [0.742, 0.032, 1.338], v: 0.015, f: 0.5}   # over the other
  - {x: [0.752, 0.05, 1.285], v: 0.02, f: 1.5}  # down the cheek
  - {x: [0.722, 0.0, 1.30], v: 0.015, f: 1.0}   # over the nose
  - {x: [0.752, -0.05, 1.285], v: 0.02, f: 1.5} # the other cheek
  - {x: [0.738, 0.0, 1.252], v: 0.015, f: 1.0}  # round the mouth
  - {x: [0.748, 0.0, 1.205], v: 0.02, f: 1.5}   # chin
  - {x: [0.63, 0.0, 1.20], v: 0.03, f: 0.0}     # lifting off
  - {x: [0.35, 0.0, 1.10], v: 0.04, f: 0.0}     # back by the robot
