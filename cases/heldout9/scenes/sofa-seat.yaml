# cases/heldout9: held-back set, never tune on it (see README.md)
name: sofa-seat
description: Lint-roll a sofa seat; the robot stands behind the coffee table, so left
  is -x and forward is +y; strokes pass the TV remote, the cushion gap, the reading
  glasses and the armrest.
frame:
  up: [0, 0, 1]
  left: [-1, 0, 0]
  forward: [0, 1, 0]
landmarks:
  TV remote: [-0.3, 0.6, 0.46]
  cushion gap: [0.0, 0.74, 0.44]
  reading glasses: [0.22, 0.58, 0.46]
  armrest: [0.44, 0.76, 0.5]
waypoints:
- x: [0, 0.3, 0.8]
  v: 0.05
  f: 0
- x: [-0.3, 0.58, 0.56]
  v: 0.05
  f: 0
- x: [-0.3, 0.58, 0.45]
  v: 0.035
  f: 5.0
- x: [-0.2, 0.62, 0.45]
  v: 0.035
  f: 5.0
- x: [-0.08, 0.7, 0.45]
  v: 0.035
  f: 5.0
- x: [0.0, 0.76, 0.45]
  v: 0.035
  f: 5.0
- x: [0.06, 0.8, 0.45]
  v: 0.035
  f: 5.0
- x: [0.14, 0.62, 0.45]
  v: 0.035
  f: 5.0
- x: [0.22, 0.56, 0.45]
  v: 0.035
  f: 5.0
- x: [0.32, 0.62, 0.45]
  v: 0.035
  f: 5.0
- x: [0.4, 0.7, 0.45]
  v: 0.035
  f: 5.0
- x: [0.4, 0.82, 0.45]
  v: 0.035
  f: 5.0
- x: [0.3, 0.86, 0.45]
  v: 0.035
  f: 5.0
- x: [0.3, 0.8, 0.62]
  v: 0.05
  f: 0
- x: [0.1, 0.4, 0.85]
  v: 0.05
  f: 0
