name: bed-table
description: 'Wipe a hospital overbed table across the patient''s lap, in the patient''s frame: the robot
  stands across the bed, so forward (away from the patient) is +y and left is -x. A loop round the table
  edge past the tissue box, the water jug, the reading glasses, the call button and the pill cup.'
frame:
  up: [0, 0, 1]
  forward: [0, 1, 0]
  left: [-1, 0, 0]
landmarks:
  water jug: [0.78, 0.7, 0.88]
  tissue box: [0.18, 0.6, 0.9]
  pill cup: [0.36, 0.42, 0.87]
  reading glasses: [0.66, 0.43, 0.86]
  call button: [0.47, 0.3, 0.86]
waypoints:
- x: [0.45, 0.95, 1.1]
  v: 0.04
  f: 0.0
- x: [0.22, 0.72, 0.95]
  v: 0.04
  f: 0.0
- x: [0.22, 0.64, 0.852]
  v: 0.04
  f: 4.0
- x: [0.36, 0.64, 0.852]
  v: 0.04
  f: 4.0
- x: [0.5, 0.64, 0.852]
  v: 0.04
  f: 4.0
- x: [0.64, 0.64, 0.852]
  v: 0.04
  f: 4.0
- x: [0.78, 0.64, 0.852]
  v: 0.04
  f: 4.0
- x: [0.78, 0.52, 0.852]
  v: 0.04
  f: 4.0
- x: [0.72, 0.4, 0.852]
  v: 0.04
  f: 4.0
- x: [0.58, 0.38, 0.852]
  v: 0.04
  f: 4.0
- x: [0.47, 0.36, 0.852]
  v: 0.04
  f: 4.0
- x: [0.34, 0.38, 0.852]
  v: 0.04
  f: 4.0
- x: [0.22, 0.45, 0.852]
  v: 0.04
  f: 4.0
- x: [0.2, 0.55, 0.852]
  v: 0.04
  f: 4.0
- x: [0.26, 0.55, 1.0]
  v: 0.04
  f: 0.0
- x: [0.45, 0.95, 1.1]
  v: 0.04
  f: 0.0
