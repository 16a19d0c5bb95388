# cases/heldout19: held-back set, never tune on it (see README.md)
name: tea-trolley
description: Wipe the top tray of a tea trolley parked at an angle, in three lengthwise strips around the tea things.
frame:
  up: [0, 0, 1]
  left: [0.643, 0.766, 0.0]
  forward: [0.766, -0.643, 0.0]
landmarks:
  teapot: [0.506, 0.108, 0.82]
  biscuit tin: [0.351, -0.076, 0.82]
  sugar bowl: [0.68, -0.104, 0.82]
  milk jug: [0.903, -0.212, 0.82]
  stack of cups: [0.748, -0.396, 0.82]
waypoints:
- x: [0.128, 0.281, 1.0]
  v: 0.04
  f: 0.0
- x: [0.457, 0.253, 0.9]
  v: 0.04
  f: 0.0
- x: [0.457, 0.253, 0.78]
  v: 0.04
  f: 4.0
- x: [0.557, 0.169, 0.78]
  v: 0.04
  f: 4.0
- x: [0.749, 0.008, 0.78]
  v: 0.04
  f: 4.0
- x: [0.948, -0.159, 0.78]
  v: 0.04
  f: 4.0
- x: [1.04, -0.236, 0.78]
  v: 0.04
  f: 4.0
- x: [0.911, -0.389, 0.78]
  v: 0.04
  f: 4.0
- x: [0.635, -0.158, 0.78]
  v: 0.04
  f: 4.0
- x: [0.329, 0.099, 0.78]
  v: 0.04
  f: 4.0
- x: [0.207, -0.046, 0.78]
  v: 0.04
  f: 4.0
- x: [0.306, -0.13, 0.78]
  v: 0.04
  f: 4.0
- x: [0.498, -0.29, 0.78]
  v: 0.04
  f: 4.0
- x: [0.697, -0.457, 0.78]
  v: 0.04
  f: 4.0
- x: [0.789, -0.535, 0.78]
  v: 0.04
  f: 4.0
- x: [0.789, -0.535, 0.9]
  v: 0.04
  f: 0.0
- x: [0.128, 0.281, 1.0]
  v: 0.04
  f: 0.0
