name: cannula-balm
description: >-
  Seated person on nasal oxygen, robot in front: dab barrier balm over the top of the left ear,
  under the nostrils, then over the top of the right ear, where the tubing rubs.
landmarks:
  nose: [0.72, 0.0, 1.24]
  mouth: [0.73, 0.0, 1.175]
  chin: [0.745, 0.0, 1.11]
  left eye: [0.75, -0.032, 1.285]
  right eye: [0.75, 0.032, 1.285]
  left ear: [0.84, -0.08, 1.28]
  right ear: [0.84, 0.08, 1.28]
waypoints:
- {x: [0.35, 0.0, 1.22], v: 0.04, f: 0.0}
- {x: [0.62, -0.12, 1.31], v: 0.03, f: 0.0}
- {x: [0.815, -0.088, 1.295], v: 0.02, f: 1.0}
- {x: [0.865, -0.088, 1.29], v: 0.02, f: 1.0}
- {x: [0.84, -0.18, 1.33], v: 0.03, f: 0.0}
- {x: [0.63, -0.06, 1.23], v: 0.03, f: 0.0}
- {x: [0.705, -0.018, 1.222], v: 0.015, f: 0.8}
- {x: [0.705, 0.018, 1.222], v: 0.015, f: 0.8}
- {x: [0.63, 0.06, 1.23], v: 0.03, f: 0.0}
- {x: [0.84, 0.18, 1.33], v: 0.03, f: 0.0}
- {x: [0.815, 0.088, 1.295], v: 0.02, f: 1.0}
- {x: [0.865, 0.088, 1.29], v: 0.02, f: 1.0}
- {x: [0.84, 0.18, 1.33], v: 0.03, f: 0.0}
- {x: [0.35, 0.0, 1.22], v: 0.04, f: 0.0}
