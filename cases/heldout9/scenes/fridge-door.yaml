# cases/heldout9: held-back set, never tune on it (see README.md)
name: fridge-door
description: Wipe the front of a fridge door that stands turned 45 degrees to the
  robot base (forward is [0.707, 0.707, 0]); rows past the magnet, the handle, the
  ice dispenser and the freezer drawer.
frame:
  up: [0, 0, 1]
  left: [-0.7071, 0.7071, 0]
  forward: [0.7071, 0.7071, 0]
landmarks:
  shopping list magnet: [0.318, 0.53, 1.4]
  door handle: [0.559, 0.247, 1.05]
  ice dispenser: [0.339, 0.509, 1.12]
  freezer drawer handle: [0.424, 0.424, 0.78]
waypoints:
- x: [0.212, 0.212, 1.25]
  v: 0.05
  f: 0
- x: [0.226, 0.481, 1.38]
  v: 0.05
  f: 0
- x: [0.297, 0.552, 1.38]
  v: 0.04
  f: 4.0
- x: [0.368, 0.481, 1.38]
  v: 0.04
  f: 4.0
- x: [0.46, 0.389, 1.38]
  v: 0.04
  f: 4.0
- x: [0.566, 0.283, 1.3]
  v: 0.04
  f: 4.0
- x: [0.566, 0.283, 1.1]
  v: 0.04
  f: 4.0
- x: [0.481, 0.368, 1.1]
  v: 0.04
  f: 4.0
- x: [0.389, 0.46, 1.1]
  v: 0.04
  f: 4.0
- x: [0.297, 0.552, 1.1]
  v: 0.04
  f: 4.0
- x: [0.339, 0.509, 0.92]
  v: 0.04
  f: 4.0
- x: [0.424, 0.424, 0.8]
  v: 0.04
  f: 4.0
- x: [0.509, 0.339, 0.8]
  v: 0.04
  f: 4.0
- x: [0.438, 0.269, 0.85]
  v: 0.05
  f: 0
- x: [0.212, 0.212, 1.0]
  v: 0.05
  f: 0
