name: haircut-clippings
description: After a haircut, brush loose clippings off the back of the neck, both shoulders and the top of the head (robot behind a seated person).
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [1, 0, 0]
landmarks:
  head: [0.05, 0.0, 1.52]
  neck: [0.0, 0.0, 1.28]
  left shoulder: [0.02, 0.22, 1.17]
  right shoulder: [0.02, -0.22, 1.17]
waypoints:
  - {x: [-0.35, 0.0, 1.45], v: 0.05, f: 0.0}
  - {x: [-0.10, 0.0, 1.36], v: 0.05, f: 0.0}
  - {x: [-0.03, 0.0, 1.29], v: 0.04, f: 1.5}
  - {x: [-0.02, 0.12, 1.23], v: 0.04, f: 1.5}
  - {x: [0.0, 0.22, 1.19], v: 0.04, f: 1.5}
  - {x: [-0.05, 0.22, 1.31], v: 0.05, f: 0.0}
  - {x: [-0.03, 0.0, 1.29], v: 0.04, f: 1.5}
  - {x: [-0.02, -0.12, 1.23], v: 0.04, f: 1.5}
  - {x: [0.0, -0.22, 1.19], v: 0.04, f: 1.5}
  - {x: [-0.05, -0.22, 1.31], v: 0.05, f: 0.0}
  - {x: [0.03, 0.0, 1.54], v: 0.04, f: 1.0}
  - {x: [-0.03, 0.0, 1.50], v: 0.04, f: 1.0}
  - {x: [-0.20, 0.0, 1.56], v: 0.05, f: 0.0}
  - {x: [-0.40, 0.0, 1.45], v: 0.05, f: 0.0}
