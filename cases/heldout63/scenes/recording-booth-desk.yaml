# cases/heldout63: held-back set, never tune on it (see README.md)
name: recording-booth-desk
description: Dust the recording booth desk in two passes, front then back, past the gear on it.
frame:
  up: [0, 0, 1]
  left: [-0.766, -0.6428, 0.0]
  forward: [-0.6428, 0.766, 0.0]
landmarks:
  headphones: [0.3002, 0.6066, 0.78]
  lyric sheets: [0.0346, 0.4098, 0.745]
  water bottle: [-0.1236, 0.2249, 0.79]
  desk lamp: [-0.3241, 0.4483, 0.8]
  microphone stand: [-0.0814, 0.6258, 0.8]
  audio interface: [0.1358, 0.7558, 0.77]
waypoints:
- x: [0.2464, 0.2351, 1.04]
  v: 0.05
  f: 0.0
- x: [0.2466, 0.5616, 0.9]
  v: 0.05
  f: 0.0
- x: [0.2466, 0.5616, 0.74]
  v: 0.03
  f: 2.0
- x: [0.1623, 0.4909, 0.74]
  v: 0.03
  f: 2.0
- x: [0.0857, 0.4266, 0.74]
  v: 0.03
  f: 2.0
- x: [0.0091, 0.3623, 0.74]
  v: 0.03
  f: 2.0
- x: [-0.0828, 0.2852, 0.74]
  v: 0.03
  f: 2.0
- x: [-0.1728, 0.3924, 0.74]
  v: 0.03
  f: 2.0
- x: [-0.2576, 0.4779, 0.74]
  v: 0.03
  f: 2.0
- x: [-0.1348, 0.5027, 0.74]
  v: 0.03
  f: 2.0
- x: [-0.0658, 0.5605, 0.74]
  v: 0.03
  f: 2.0
- x: [0.0031, 0.6184, 0.74]
  v: 0.03
  f: 2.0
- x: [0.0951, 0.6955, 0.74]
  v: 0.03
  f: 2.0
- x: [0.0951, 0.6955, 0.9]
  v: 0.05
  f: 0.0
- x: [0.2464, 0.2351, 1.04]
  v: 0.05
  f: 0.0
