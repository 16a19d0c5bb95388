name: ironing-board
description: 'Press a shirt laid on an ironing board: collar, then breast pocket, then left cuff. The board is turned 30 degrees about the vertical, so the speaker''s forward (along the board, towards the narrow nose) is [0.866, 0.5, 0] and left is [-0.5, 0.866, 0].'
frame:
  up: [0, 0, 1]
  left: [-0.5, 0.866, 0]
  forward: [0.866, 0.5, 0]
landmarks:
  collar: [0.817, 0.125, 0.87]
  breast pocket: [0.583, 0.129, 0.87]
  left cuff: [0.57, -0.248, 0.87]
  iron rest: [0.156, -0.071, 0.9]
waypoints:
- {x: [0.29, -0.063, 1.05], v: 0.05, f: 0.0}
- {x: [0.792, 0.168, 0.97], v: 0.05, f: 0.0}
- {x: [0.827, 0.166, 0.87], v: 0.03, f: 5.0}
- {x: [0.802, 0.07, 0.87], v: 0.03, f: 5.0}
- {x: [0.827, 0.166, 0.87], v: 0.03, f: 5.0}
- {x: [0.802, 0.07, 0.87], v: 0.03, f: 5.0}
- {x: [0.599, 0.161, 0.87], v: 0.04, f: 4.0}
- {x: [0.567, 0.097, 0.87], v: 0.04, f: 4.0}
- {x: [0.599, 0.161, 0.87], v: 0.04, f: 4.0}
- {x: [0.567, 0.097, 0.87], v: 0.04, f: 4.0}
- {x: [0.586, -0.216, 0.87], v: 0.04, f: 6.0}
- {x: [0.554, -0.281, 0.87], v: 0.04, f: 6.0}
- {x: [0.586, -0.216, 0.87], v: 0.04, f: 6.0}
- {x: [0.554, -0.281, 0.87], v: 0.04, f: 6.0}
- {x: [0.57, -0.248, 1.0], v: 0.05, f: 0.0}
- {x: [0.348, -0.123, 1.05], v: 0.05, f: 0.0}
- {x: [0.279, 0.115, 1.08], v: 0.05, f: 0.0}
