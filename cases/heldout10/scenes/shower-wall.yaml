name: shower-wall
description: 'Scrub the tiled shower wall in three rows around the soap dish, grab
  rail and mixer tap. The wall is turned 20 degrees from the robot axes, so the frame
  is turned too: left runs along the tiles, forward points into the wall.'
frame:
  up: [0, 0, 1]
  left: [0.342, 0.94, 0.0]
  forward: [0.94, -0.342, 0.0]
landmarks:
  soap dish: [0.85, 0.195, 1.27]
  grab rail: [0.696, -0.228, 1.28]
  mixer tap: [0.771, -0.021, 1.07]
  shower head: [0.706, 0.034, 1.75]
waypoints:
- x: [0.3, 0.0, 1.3]
  v: 0.04
  f: 0
- x: [0.602, -0.194, 1.35]
  v: 0.04
  f: 0
- x: [0.714, -0.235, 1.35]
  v: 0.04
  f: 6.0
- x: [0.766, -0.094, 1.35]
  v: 0.04
  f: 6.0
- x: [0.817, 0.047, 1.35]
  v: 0.04
  f: 6.0
- x: [0.868, 0.188, 1.35]
  v: 0.04
  f: 6.0
- x: [0.868, 0.188, 1.2]
  v: 0.04
  f: 6.0
- x: [0.817, 0.047, 1.2]
  v: 0.04
  f: 6.0
- x: [0.766, -0.094, 1.2]
  v: 0.04
  f: 6.0
- x: [0.714, -0.235, 1.2]
  v: 0.04
  f: 6.0
- x: [0.714, -0.235, 1.05]
  v: 0.04
  f: 6.0
- x: [0.766, -0.094, 1.05]
  v: 0.04
  f: 6.0
- x: [0.817, 0.047, 1.05]
  v: 0.04
  f: 6.0
- x: [0.868, 0.188, 1.05]
  v: 0.04
  f: 6.0
- x: [0.756, 0.229, 1.05]
  v: 0.04
  f: 0
- x: [0.3, 0.0, 1.3]
  v: 0.04
  f: 0
