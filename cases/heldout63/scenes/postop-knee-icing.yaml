name: postop-knee-icing
description: >-
  Ice the right knee after surgery: lower a cold pack onto the kneecap and glide it gently round
  the joint, lift it across to the front of the lower thigh and glide there, then lift away.
  The person sits back in a recliner with the right leg out straight on a footstool.
landmarks:
  right knee: [0.55, 0.10, 0.60]
  right thigh: [0.82, 0.10, 0.61]
  right hip: [1.02, 0.10, 0.58]
  right shin: [0.33, 0.10, 0.56]
  right ankle: [0.12, 0.10, 0.53]
  left knee: [0.55, -0.15, 0.60]
waypoints:
  - {x: [0.40, 0.32, 0.85], v: 0.04, f: 0.0}
  - {x: [0.55, 0.13, 0.82], v: 0.04, f: 0.0}
  - {x: [0.55, 0.10, 0.62], v: 0.02, f: 4.0}
  - {x: [0.58, 0.13, 0.62], v: 0.02, f: 4.0}
  - {x: [0.55, 0.06, 0.62], v: 0.02, f: 4.0}
  - {x: [0.51, 0.10, 0.62], v: 0.02, f: 4.0}
  - {x: [0.55, 0.10, 0.62], v: 0.02, f: 4.0}
  - {x: [0.66, 0.10, 0.80], v: 0.04, f: 0.0}
  - {x: [0.82, 0.10, 0.63], v: 0.02, f: 3.0}
  - {x: [0.86, 0.10, 0.63], v: 0.02, f: 3.0}
  - {x: [0.78, 0.10, 0.63], v: 0.02, f: 3.0}
  - {x: [0.82, 0.10, 0.63], v: 0.02, f: 3.0}
  - {x: [0.82, 0.14, 0.85], v: 0.04, f: 0.0}
  - {x: [0.55, 0.32, 0.90], v: 0.04, f: 0.0}
  - {x: [0.40, 0.32, 0.85], v: 0.04, f: 0.0}
