# cases/heldout16: held-back set, never tune on it (see README.md)
name: shin-cream
description: Rub cream up the right shin from ankle to knee, three strokes; the person
  sits with the leg on a footstool, facing the robot.
frame:
  up: [0, 0, 1]
  down: [0, 0, -1]
  left: [0, -1, 0]
  right: [0, 1, 0]
  forward: [-1, 0, 0]
  back: [1, 0, 0]
landmarks:
  right foot: [0.4, 0.15, 0.52]
  right ankle: [0.5, 0.15, 0.45]
  right shin: [0.67, 0.15, 0.5]
  right knee: [0.85, 0.15, 0.55]
  left ankle: [0.5, -0.12, 0.45]
  left knee: [0.85, -0.12, 0.55]
  right hip: [1.15, 0.15, 0.62]
waypoints:
- x: [0.3, 0.15, 0.75]
  v: 0.04
  f: 0.0
- x: [0.48, 0.15, 0.62]
  v: 0.04
  f: 0.0
- x: [0.52, 0.15, 0.5]
  v: 0.03
  f: 4.0
- x: [0.67, 0.15, 0.54]
  v: 0.03
  f: 4.0
- x: [0.83, 0.15, 0.59]
  v: 0.03
  f: 4.0
- x: [0.83, 0.15, 0.7]
  v: 0.04
  f: 0.0
- x: [0.52, 0.15, 0.62]
  v: 0.04
  f: 0.0
- x: [0.52, 0.15, 0.5]
  v: 0.03
  f: 4.0
- x: [0.67, 0.15, 0.54]
  v: 0.03
  f: 4.0
- x: [0.83, 0.15, 0.59]
  v: 0.03
  f: 4.0
- x: [0.83, 0.15, 0.7]
  v: 0.04
  f: 0.0
- x: [0.52, 0.15, 0.62]
  v: 0.04
  f: 0.0
- x: [0.52, 0.15, 0.5]
  v: 0.03
  f: 4.0
- x: [0.67, 0.15, 0.54]
  v: 0.03
  f: 4.0
- x: [0.83, 0.15, 0.59]
  v: 0.03
  f: 4.0
- x: [0.83, 0.15, 0.72]
  v: 0.04
  f: 0.0
- x: [0.55, 0.15, 0.85]
  v: 0.04
  f: 0.0
- x: [0.3, 0.15, 0.75]
  v: 0.04
  f: 0.0
