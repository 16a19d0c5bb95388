# cases/heldout4: held-back set, never tune on it (see README.md)
name: window-cleaning
description: Clean a vertical window pane in four horizontal strokes, top to bottom, around a window latch, a bird sticker on the glass, a potted plant on the sill and the curtain rail above. The speaker stands facing the window, which is toward -y, so left is +x.
frame:
  forward: [0, -1, 0]
  left: [1, 0, 0]
  up: [0, 0, 1]
landmarks:
  curtain rail: [0.0, -0.58, 1.7]
  window latch: [-0.38, -0.6, 1.44]
  bird sticker: [0.24, -0.6, 1.26]
  potted plant: [0.28, -0.55, 1.02]
waypoints:
- x: [0.0, -0.3, 1.2]
  v: 0.05
  f: 0.0
- x: [0.3, -0.5, 1.62]
  v: 0.05
  f: 0.0
- x: [0.3, -0.6, 1.62]
  v: 0.04
  f: 4.0
- x: [0.0, -0.6, 1.62]
  v: 0.04
  f: 4.0
- x: [-0.3, -0.6, 1.62]
  v: 0.04
  f: 4.0
- x: [-0.3, -0.6, 1.44]
  v: 0.04
  f: 4.0
- x: [0.0, -0.6, 1.44]
  v: 0.04
  f: 4.0
- x: [0.3, -0.6, 1.44]
  v: 0.04
  f: 4.0
- x: [0.3, -0.6, 1.26]
  v: 0.04
  f: 4.0
- x: [0.0, -0.6, 1.26]
  v: 0.04
  f: 4.0
- x: [-0.3, -0.6, 1.26]
  v: 0.04
  f: 4.0
- x: [-0.3, -0.6, 1.08]
  v: 0.04
  f: 4.0
- x: [0.0, -0.6, 1.08]
  v: 0.04
  f: 4.0
- x: [0.3, -0.6, 1.08]
  v: 0.04
  f: 4.0
- x: [0.3, -0.45, 1.08]
  v: 0.05
  f: 0.0
- x: [0.0, -0.3, 1.2]
  v: 0.05
  f: 0.0
