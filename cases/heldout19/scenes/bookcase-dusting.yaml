# cases/heldout19: held-back set, never tune on it (see README.md)
name: bookcase-dusting
description: Dust the middle shelf of a bookcase that stands at an angle, front strip then back strip, around the ornaments.
frame:
  up: [0, 0, 1]
  left: [-0.5, 0.866, 0.0]
  forward: [0.866, 0.5, 0.0]
landmarks:
  carriage clock: [0.424, 0.458, 1.08]
  wedding photo: [0.553, 0.256, 1.09]
  china dog: [0.664, 0.043, 1.08]
  brass candlestick: [0.793, -0.16, 1.09]
  pile of paperbacks: [0.904, -0.373, 1.08]
waypoints:
- x: [0.247, -0.175, 1.25]
  v: 0.03
  f: 0.0
- x: [0.302, 0.55, 1.16]
  v: 0.03
  f: 0.0
- x: [0.293, 0.545, 1.05]
  v: 0.03
  f: 2.0
- x: [0.363, 0.423, 1.05]
  v: 0.03
  f: 2.0
- x: [0.483, 0.216, 1.05]
  v: 0.03
  f: 2.0
- x: [0.603, 0.008, 1.05]
  v: 0.03
  f: 2.0
- x: [0.723, -0.2, 1.05]
  v: 0.03
  f: 2.0
- x: [0.843, -0.408, 1.05]
  v: 0.03
  f: 2.0
- x: [0.893, -0.495, 1.05]
  v: 0.03
  f: 2.0
- x: [1.023, -0.42, 1.05]
  v: 0.03
  f: 2.0
- x: [0.973, -0.333, 1.05]
  v: 0.03
  f: 2.0
- x: [0.853, -0.125, 1.05]
  v: 0.03
  f: 2.0
- x: [0.733, 0.083, 1.05]
  v: 0.03
  f: 2.0
- x: [0.613, 0.291, 1.05]
  v: 0.03
  f: 2.0
- x: [0.493, 0.498, 1.05]
  v: 0.03
  f: 2.0
- x: [0.423, 0.62, 1.05]
  v: 0.03
  f: 2.0
- x: [0.337, 0.57, 1.17]
  v: 0.03
  f: 0.0
- x: [0.247, -0.175, 1.25]
  v: 0.03
  f: 0.0
