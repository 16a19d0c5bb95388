# cases/heldout40: held-back set, never tune on it (see README.md)
name: print-room-worktop
description: Wipe the print-room worktop beside the copier in four strokes, working
  round the office supplies.
frame:
  up: [0, 0, 1]
  left: [-0.6428, 0.766, 0.0]
  forward: [0.766, 0.6428, 0.0]
landmarks:
  paper guillotine: [0.215, 0.359, 0.93]
  hole punch: [0.501, -0.106, 0.94]
  stapler: [0.885, -0.097, 0.92]
  stack of envelopes: [0.49, 0.25, 0.92]
  label printer: [0.565, 0.627, 0.95]
  ream of paper: [0.813, 0.208, 0.94]
  photocopier: [1.067, 0.029, 0.95]
waypoints:
- x: [0.273, -0.114, 1.15]
  v: 0.05
  f: 0.0
- x: [0.211, 0.303, 1.05]
  v: 0.05
  f: 0.0
- x: [0.211, 0.303, 0.9]
  v: 0.035
  f: 4.0
- x: [0.379, 0.444, 0.9]
  v: 0.035
  f: 4.0
- x: [0.548, 0.586, 0.9]
  v: 0.035
  f: 4.0
- x: [0.702, 0.402, 0.9]
  v: 0.035
  f: 4.0
- x: [0.533, 0.26, 0.9]
  v: 0.035
  f: 4.0
- x: [0.365, 0.119, 0.9]
  v: 0.035
  f: 4.0
- x: [0.519, -0.065, 0.9]
  v: 0.035
  f: 4.0
- x: [0.688, 0.077, 0.9]
  v: 0.035
  f: 4.0
- x: [0.856, 0.218, 0.9]
  v: 0.035
  f: 4.0
- x: [1.01, 0.034, 0.9]
  v: 0.035
  f: 4.0
- x: [0.842, -0.107, 0.9]
  v: 0.035
  f: 4.0
- x: [0.673, -0.249, 0.9]
  v: 0.035
  f: 4.0
- x: [0.673, -0.249, 1.06]
  v: 0.05
  f: 0.0
- x: [0.273, -0.114, 1.15]
  v: 0.05
  f: 0.0
