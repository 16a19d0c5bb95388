name: scalp-lotion
description: >-
  Seated person facing the robot. Dab a medicated scalp lotion with a soft applicator pad along
  two partings from the hairline over the crown to the back of the head, down to the nape, then
  behind and above the left ear.
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
  forward: [-1, 0, 0]
landmarks:
  forehead: [0.66, 0.0, 1.26]
  top of the head: [0.75, 0.0, 1.33]
  back of the head: [0.84, 0.0, 1.24]
  nape of the neck: [0.84, 0.0, 1.10]
  left ear: [0.76, -0.08, 1.19]
  right ear: [0.76, 0.08, 1.19]
waypoints:
  - {x: [0.45, 0.00, 1.45], v: 0.04, f: 0.0}
  - {x: [0.60, -0.03, 1.38], v: 0.03, f: 0.0}
  - {x: [0.67, -0.03, 1.30], v: 0.02, f: 2.0}
  - {x: [0.75, -0.03, 1.345], v: 0.02, f: 2.0}
  - {x: [0.83, -0.03, 1.27], v: 0.02, f: 2.0}
  - {x: [0.70, 0.03, 1.43], v: 0.03, f: 0.0}
  - {x: [0.67, 0.03, 1.30], v: 0.02, f: 2.0}
  - {x: [0.75, 0.03, 1.345], v: 0.02, f: 2.0}
  - {x: [0.83, 0.03, 1.27], v: 0.02, f: 2.0}
  - {x: [0.85, 0.00, 1.14], v: 0.02, f: 2.0}
  - {x: [0.84, -0.10, 1.28], v: 0.03, f: 0.0}
  - {x: [0.79, -0.09, 1.21], v: 0.02, f: 1.5}
  - {x: [0.77, -0.09, 1.25], v: 0.02, f: 1.5}
  - {x: [0.70, -0.20, 1.35], v: 0.04, f: 0.0}
  - {x: [0.45, 0.00, 1.45], v: 0.04, f: 0.0}
