name: foot-top-cream
description: >-
  Seated with both bare feet up on a low stool; moisturising cream is smoothed over the top of
  each foot from the toes up to just above the ankle bone, twice on the left foot, then twice on
  the right.
landmarks:
  left toes: [0.38, 0.12, 0.29]
  left ankle: [0.58, 0.12, 0.38]
  right toes: [0.38, -0.12, 0.29]
  right ankle: [0.58, -0.12, 0.38]
  left knee: [0.92, 0.13, 0.52]
  right knee: [0.92, -0.13, 0.52]
waypoints:
  - {x: [0.20, 0.0, 0.62], v: 0.04, f: 0.0}
  - {x: [0.37, 0.12, 0.44], v: 0.04, f: 0.0}
  - {x: [0.37, 0.12, 0.30], v: 0.02, f: 2.0}
  - {x: [0.59, 0.12, 0.395], v: 0.02, f: 2.0}
  - {x: [0.59, 0.12, 0.52], v: 0.04, f: 0.0}
  - {x: [0.37, 0.12, 0.44], v: 0.04, f: 0.0}
  - {x: [0.37, 0.12, 0.30], v: 0.02, f: 2.0}
  - {x: [0.59, 0.12, 0.395], v: 0.02, f: 2.0}
  - {x: [0.59, 0.12, 0.52], v: 0.04, f: 0.0}
  - {x: [0.37, -0.12, 0.44], v: 0.04, f: 0.0}
  - {x: [0.37, -0.12, 0.30], v: 0.02, f: 2.0}
  - {x: [0.59, -0.12, 0.395], v: 0.02, f: 2.0}
  - {x: [0.59, -0.12, 0.52], v: 0.04, f: 0.0}
  - {x: [0.37, -0.12, 0.44], v: 0.04, f: 0.0}
  - {x: [0.37, -0.12, 0.30], v: 0.02, f: 2.0}
  - {x: [0.59, -0.12, 0.395], v: 0.02, f: 2.0}
  - {x: [0.59, -0.12, 0.52], v: 0.04, f: 0.0}
  - {x: [0.30, -0.05, 0.58], v: 0.04, f: 0.0}
  - {x: [0.20, 0.0, 0.62], v: 0.04, f: 0.0}
