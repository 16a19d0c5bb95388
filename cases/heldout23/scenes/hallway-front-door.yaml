# cases/heldout23: held-back set, never tune on it (see README.md)
name: hallway-front-door
description: Wipe down the inside of the front door in the hallway, around its fittings.
frame:
  up: [0.0, 0.0, 1.0]
  left: [-0.469, 0.883, 0.0]
  forward: [0.883, 0.469, 0.0]
landmarks:
  letterbox: [0.771, 0.215, 0.85]
  door handle: [0.894, -0.059, 1.0]
  spy hole: [0.78, 0.22, 1.55]
  door chain: [0.889, -0.028, 1.36]
  coat hook: [0.627, 0.422, 1.7]
waypoints:
- x: [0.427, 0.032, 1.2]
  v: 0.03
  f: 0.0
- x: [0.601, 0.238, 1.6]
  v: 0.03
  f: 0.0
- x: [0.663, 0.441, 1.67]
  v: 0.03
  f: 5.0
- x: [0.724, 0.326, 1.58]
  v: 0.03
  f: 5.0
- x: [0.771, 0.238, 1.54]
  v: 0.03
  f: 5.0
- x: [0.841, 0.105, 1.45]
  v: 0.03
  f: 5.0
- x: [0.897, -0.001, 1.37]
  v: 0.03
  f: 5.0
- x: [0.907, -0.018, 1.18]
  v: 0.03
  f: 5.0
- x: [0.911, -0.027, 1.02]
  v: 0.03
  f: 5.0
- x: [0.836, 0.114, 0.92]
  v: 0.03
  f: 5.0
- x: [0.766, 0.246, 0.86]
  v: 0.03
  f: 5.0
- x: [0.66, 0.19, 0.86]
  v: 0.03
  f: 0.0
- x: [0.427, 0.032, 1.2]
  v: 0.03
  f: 0.0
