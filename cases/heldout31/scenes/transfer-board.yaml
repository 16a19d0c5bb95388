name: transfer-board
description: Slide a transfer board under the right thigh and buttock of a person sitting on the edge of the bed, ready for a sideways transfer to a wheelchair; touch down near the knee, slide along the thigh, work it under the hip with a wiggle, then let go and back away.
landmarks:
  right knee: [0.46, -0.2, 0.55]
  right thigh: [0.23, -0.2, 0.56]
  right hip: [0.0, -0.2, 0.52]
  left knee: [0.46, 0.2, 0.55]
  left hip: [0.0, 0.2, 0.52]
waypoints:
- {x: [0.4, -0.6, 0.8], v: 0.04, f: 0.0}
- {x: [0.42, -0.3, 0.7], v: 0.04, f: 0.0}
- {x: [0.44, -0.22, 0.575], v: 0.025, f: 3.0}
- {x: [0.23, -0.23, 0.575], v: 0.025, f: 3.0}
- {x: [0.03, -0.23, 0.54], v: 0.02, f: 5.0}
- {x: [0.02, -0.17, 0.51], v: 0.02, f: 5.0}
- {x: [0.03, -0.21, 0.525], v: 0.02, f: 5.0}
- {x: [0.02, -0.16, 0.505], v: 0.02, f: 5.0}
- {x: [0.06, -0.32, 0.6], v: 0.04, f: 0.0}
- {x: [0.25, -0.5, 0.75], v: 0.04, f: 0.0}
- {x: [0.4, -0.6, 0.8], v: 0.04, f: 0.0}
