# cases/heldout16: held-back set, never tune on it (see README.md)
name: underarm-wash
description: Wash under the raised left arm with a soapy cloth, from the armpit down
  the side to the waist, three strokes.
landmarks:
  left armpit: [0.7, -0.2, 1.1]
  left waist: [0.7, -0.24, 0.82]
  left elbow: [0.68, -0.32, 1.42]
  left shoulder: [0.78, -0.18, 1.3]
  right armpit: [0.7, 0.2, 1.1]
  chest: [0.8, 0.0, 1.15]
waypoints:
- x: [0.4, -0.25, 1.15]
  v: 0.04
  f: 0.0
- x: [0.58, -0.22, 1.12]
  v: 0.04
  f: 0.0
- x: [0.68, -0.21, 1.08]
  v: 0.03
  f: 3.0
- x: [0.68, -0.22, 1.02]
  v: 0.03
  f: 3.0
- x: [0.68, -0.24, 0.85]
  v: 0.03
  f: 5.0
- x: [0.6, -0.24, 0.9]
  v: 0.04
  f: 0.0
- x: [0.6, -0.22, 1.08]
  v: 0.04
  f: 0.0
- x: [0.68, -0.21, 1.08]
  v: 0.03
  f: 3.0
- x: [0.68, -0.22, 1.02]
  v: 0.03
  f: 3.0
- x: [0.68, -0.24, 0.85]
  v: 0.03
  f: 5.0
- x: [0.6, -0.24, 0.9]
  v: 0.04
  f: 0.0
- x: [0.6, -0.22, 1.08]
  v: 0.04
  f: 0.0
- x: [0.68, -0.21, 1.08]
  v: 0.03
  f: 3.0
- x: [0.68, -0.22, 1.02]
  v: 0.03
  f: 3.0
- x: [0.68, -0.24, 0.85]
  v: 0.03
  f: 5.0
- x: [0.6, -0.24, 0.9]
  v: 0.04
  f: 0.0
- x: [0.45, -0.25, 1.05]
  v: 0.04
  f: 0.0
- x: [0.4, -0.25, 1.15]
  v: 0.04
  f: 0.0
