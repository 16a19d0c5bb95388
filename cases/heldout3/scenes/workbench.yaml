name: workbench
description: Sand a shelf board clamped on a workbench in two lengthwise passes, past a vise, a paint tin and a toolbox.
frame:                      # the speaker stands at the far side of the bench (x = 1.0), facing the robot
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  vise: [0.45, -0.02, 0.76]
  paint tin: [0.55, 0.55, 0.76]
  toolbox: [0.70, 0.25, 0.78]
waypoints:
  - {x: [0.30, 0.00, 1.00], v: 0.05, f: 0.0}   # 1 home
  - {x: [0.48, 0.00, 0.86], v: 0.05, f: 0.0}   # 2 above the board, by the vise
  - {x: [0.48, 0.00, 0.75], v: 0.03, f: 8.0}   # 3 down on the board at the vise
  - {x: [0.48, 0.25, 0.75], v: 0.03, f: 8.0}   # 4 first pass, middle
  - {x: [0.52, 0.55, 0.75], v: 0.03, f: 8.0}   # 5 end of first pass, by the paint tin
  - {x: [0.64, 0.55, 0.75], v: 0.03, f: 8.0}   # 6 step over, by the paint tin
  - {x: [0.64, 0.25, 0.75], v: 0.03, f: 8.0}   # 7 second pass, by the toolbox
  - {x: [0.64, 0.00, 0.75], v: 0.03, f: 8.0}   # 8 end of second pass
  - {x: [0.64, 0.00, 0.86], v: 0.05, f: 0.0}   # 9 lift off
  - {x: [0.30, 0.00, 1.00], v: 0.05, f: 0.0}   # 10 home
