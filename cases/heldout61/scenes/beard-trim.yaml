name: beard-trim
description: Trim the left side of a seated man's beard from below the ear along the jaw to the chin, then the neckline under the chin. The man faces the robot (his forward is -x, his left is -y).
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  chin: [0.565, 0.0, 1.10]
  mouth: [0.56, 0.0, 1.165]
  nose: [0.53, 0.0, 1.21]
  left jaw: [0.635, -0.065, 1.125]
  right jaw: [0.635, 0.065, 1.125]
  left ear: [0.665, -0.08, 1.205]
  right ear: [0.665, 0.08, 1.205]
  left cheek: [0.585, -0.05, 1.175]
  right cheek: [0.585, 0.05, 1.175]
  neck: [0.61, 0.0, 1.03]
waypoints:
  - {x: [0.30, -0.02, 1.15], v: 0.04, f: 0.0}
  - {x: [0.50, -0.14, 1.19], v: 0.03, f: 0.0}
  - {x: [0.655, -0.09, 1.175], v: 0.02, f: 1.5}
  - {x: [0.64, -0.075, 1.13], v: 0.02, f: 1.5}
  - {x: [0.60, -0.04, 1.105], v: 0.02, f: 1.5}
  - {x: [0.57, -0.005, 1.095], v: 0.02, f: 1.5}
  - {x: [0.45, -0.02, 1.08], v: 0.03, f: 0.0}
  - {x: [0.595, 0.0, 1.075], v: 0.02, f: 1.2}
  - {x: [0.615, 0.0, 1.04], v: 0.02, f: 1.2}
  - {x: [0.45, 0.0, 1.02], v: 0.03, f: 0.0}
  - {x: [0.30, -0.02, 1.15], v: 0.04, f: 0.0}
