name: shin-pad-off
description: >-
  Seated with the right leg up on a footstool: a padded protective shin guard is hooked at its
  lower edge just above the right ankle, peeled up along the front of the shin to the knee,
  lifted off and carried away.
landmarks:
  right foot: [0.30, 0.15, 0.42]
  right ankle: [0.38, 0.15, 0.44]
  right shin: [0.55, 0.15, 0.48]
  right knee: [0.74, 0.15, 0.52]
  right thigh: [0.93, 0.15, 0.57]
  left ankle: [0.38, -0.15, 0.44]
  left knee: [0.74, -0.15, 0.52]
waypoints:
  - {x: [0.20, 0.05, 0.80], v: 0.04, f: 0.0}
  - {x: [0.38, 0.15, 0.60], v: 0.04, f: 0.0}
  - {x: [0.39, 0.15, 0.475], v: 0.03, f: 3.0}
  - {x: [0.42, 0.15, 0.48], v: 0.03, f: 3.0}
  - {x: [0.55, 0.15, 0.515], v: 0.03, f: 4.0}
  - {x: [0.62, 0.15, 0.53], v: 0.03, f: 4.0}
  - {x: [0.72, 0.15, 0.56], v: 0.03, f: 3.0}
  - {x: [0.72, 0.15, 0.70], v: 0.04, f: 0.0}
  - {x: [0.40, 0.35, 0.80], v: 0.04, f: 0.0}
  - {x: [0.20, 0.05, 0.80], v: 0.04, f: 0.0}
