name: whiteboard
description: Wipe a wall-mounted whiteboard in three rows, around a sticky note, a calendar, a photo and the marker tray.
# The speaker sits behind the robot, facing the board: forward is into the board (+x),
# left is +y, up is +z. The board surface is the plane x = 0.80 m.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [1, 0, 0]
landmarks:
  sticky note: [0.80, 0.24, 1.42]
  calendar: [0.80, 0.27, 1.18]
  photo: [0.80, -0.18, 1.22]
  marker tray: [0.78, 0.0, 0.92]
waypoints:
  - {x: [0.45, 0.00, 1.20], v: 0.05, f: 0.0}   # home
  - {x: [0.70, 0.30, 1.40], v: 0.05, f: 0.0}   # approach, top-left corner
  - {x: [0.80, 0.30, 1.40], v: 0.03, f: 4.0}   # top row, from the speaker's left to right
  - {x: [0.80, 0.15, 1.40], v: 0.03, f: 4.0}
  - {x: [0.80, 0.00, 1.40], v: 0.03, f: 4.0}
  - {x: [0.80, -0.15, 1.40], v: 0.03, f: 4.0}
  - {x: [0.80, -0.30, 1.40], v: 0.03, f: 4.0}
  - {x: [0.80, -0.30, 1.20], v: 0.03, f: 4.0}  # middle row
  - {x: [0.80, -0.15, 1.20], v: 0.03, f: 4.0}
  - {x: [0.80, 0.00, 1.20], v: 0.03, f: 4.0}
  - {x: [0.80, 0.15, 1.20], v: 0.03, f: 4.0}
  - {x: [0.80, 0.30, 1.20], v: 0.03, f: 4.0}
  - {x: [0.80, 0.30, 1.00], v: 0.03, f: 4.0}  # bottom row
  - {x: [0.80, 0.15, 1.00], v: 0.03, f: 4.0}
  - {x: [0.80, 0.00, 1.00], v: 0.03, f: 4.0}
  - {x: [0.80, -0.15, 1.00], v: 0.03, f: 4.0}
  - {x: [0.80, -0.30, 1.00], v: 0.03, f: 4.0}
  - {x: [0.68, -0.30, 1.00], v: 0.05, f: 0.0}  # retreat from the board
  - {x: [0.45, 0.00, 1.20], v: 0.05, f: 0.0}   # home
