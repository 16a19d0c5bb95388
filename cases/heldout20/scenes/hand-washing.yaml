# cases/heldout20: held-back set, never tune on it (see README.md)
name: hand-washing
description: Wash the backs of both hands with a warm flannel before a meal, seated, hands resting on a lap tray; two strokes wrist to knuckles on the left hand, then on the right.
landmarks:                # the person faces the robot (-x); their right is +y
  left wrist: [0.57, -0.15, 0.74]
  left hand: [0.48, -0.15, 0.73]
  right wrist: [0.57, 0.15, 0.74]
  right hand: [0.48, 0.15, 0.73]
waypoints:
  - {x: [0.25, 0.00, 0.95], v: 0.04, f: 0.0}
  - {x: [0.57, -0.15, 0.87], v: 0.04, f: 0.0}
  - {x: [0.57, -0.15, 0.75], v: 0.02, f: 2.5}
  - {x: [0.49, -0.15, 0.74], v: 0.02, f: 2.5}
  - {x: [0.57, -0.15, 0.75], v: 0.02, f: 2.5}
  - {x: [0.49, -0.15, 0.74], v: 0.02, f: 2.5}
  - {x: [0.49, -0.15, 0.87], v: 0.04, f: 0.0}
  - {x: [0.57, 0.15, 0.87], v: 0.04, f: 0.0}
  - {x: [0.57, 0.15, 0.75], v: 0.02, f: 2.5}
  - {x: [0.49, 0.15, 0.74], v: 0.02, f: 2.5}
  - {x: [0.57, 0.15, 0.75], v: 0.02, f: 2.5}
  - {x: [0.49, 0.15, 0.74], v: 0.02, f: 2.5}
  - {x: [0.49, 0.15, 0.87], v: 0.04, f: 0.0}
  - {x: [0.35, 0.05, 0.95], v: 0.04, f: 0.0}
  - {x: [0.25, 0.00, 0.95], v: 0.04, f: 0.0}
