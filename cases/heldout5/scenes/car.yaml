name: car-dashboard
description: 'Wipe the dashboard and centre console of a left-hand-drive car, in the frame of the person
  in the passenger seat: the car sits turned 30 degrees to the left of the robot x axis (forward = toward
  the windscreen, left = toward the driver''s side, up = +z). One pass along the dashboard past the steering
  wheel, the air vent and the sat nav screen, then back along the console past the cup holder and gear
  stick.'
frame:
  up: [0, 0, 1]
  forward: [0.866, 0.5, 0.0]
  left: [-0.5, 0.866, 0.0]
landmarks:
  steering wheel: [0.483, 0.41, 0.84]
  air vent: [0.677, 0.233, 0.85]
  sat nav screen: [0.805, 0.053, 0.86]
  cup holder: [0.561, -0.065, 0.7]
  gear stick: [0.446, 0.134, 0.79]
waypoints:
- x: [0.237, 0.037, 1.0]
  v: 0.04
  f: 0.0
- x: [0.336, 0.464, 0.96]
  v: 0.04
  f: 0.0
- x: [0.501, 0.478, 0.81]
  v: 0.03
  f: 5.0
- x: [0.551, 0.392, 0.81]
  v: 0.03
  f: 5.0
- x: [0.601, 0.305, 0.81]
  v: 0.03
  f: 5.0
- x: [0.651, 0.218, 0.81]
  v: 0.03
  f: 5.0
- x: [0.701, 0.132, 0.81]
  v: 0.03
  f: 5.0
- x: [0.751, 0.045, 0.81]
  v: 0.03
  f: 5.0
- x: [0.801, -0.042, 0.81]
  v: 0.03
  f: 5.0
- x: [0.628, -0.142, 0.74]
  v: 0.03
  f: 4.0
- x: [0.578, -0.055, 0.74]
  v: 0.03
  f: 4.0
- x: [0.528, 0.032, 0.74]
  v: 0.03
  f: 4.0
- x: [0.478, 0.118, 0.74]
  v: 0.03
  f: 4.0
- x: [0.428, 0.205, 0.74]
  v: 0.03
  f: 4.0
- x: [0.406, 0.204, 0.86]
  v: 0.04
  f: 0.0
- x: [0.237, 0.037, 1.0]
  v: 0.04
  f: 0.0
