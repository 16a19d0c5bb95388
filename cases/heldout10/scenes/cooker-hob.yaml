name: cooker-hob
description: Wipe a ceramic cooker hob in three rows between the two burners, the
  control knobs at the front and a kettle at the back. The cooker stands turned 30
  degrees from the robot axes, and the frame is turned with it (forward is toward
  the back of the hob).
frame:
  up: [0, 0, 1]
  left: [-0.5, 0.866, 0.0]
  forward: [0.866, 0.5, 0.0]
landmarks:
  large burner: [0.546, 0.154, 0.91]
  small burner: [0.571, -0.19, 0.91]
  control knobs: [0.323, -0.021, 0.92]
  kettle: [0.829, -0.076, 0.95]
waypoints:
- x: [0.35, 0.0, 1.1]
  v: 0.03
  f: 0
- x: [0.327, 0.073, 1.02]
  v: 0.03
  f: 0
- x: [0.327, 0.073, 0.9]
  v: 0.03
  f: 4.0
- x: [0.402, -0.057, 0.9]
  v: 0.03
  f: 4.0
- x: [0.477, -0.187, 0.9]
  v: 0.03
  f: 4.0
- x: [0.527, -0.273, 0.9]
  v: 0.03
  f: 4.0
- x: [0.657, -0.198, 0.9]
  v: 0.03
  f: 4.0
- x: [0.607, -0.112, 0.9]
  v: 0.03
  f: 4.0
- x: [0.532, 0.018, 0.9]
  v: 0.03
  f: 4.0
- x: [0.457, 0.148, 0.9]
  v: 0.03
  f: 4.0
- x: [0.587, 0.223, 0.9]
  v: 0.03
  f: 4.0
- x: [0.662, 0.093, 0.9]
  v: 0.03
  f: 4.0
- x: [0.737, -0.037, 0.9]
  v: 0.03
  f: 4.0
- x: [0.787, -0.123, 0.9]
  v: 0.03
  f: 4.0
- x: [0.787, -0.123, 1.05]
  v: 0.03
  f: 0
- x: [0.35, 0.0, 1.1]
  v: 0.03
  f: 0
