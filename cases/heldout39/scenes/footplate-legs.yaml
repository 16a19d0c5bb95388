name: footplate-legs
description: >-
  Person seated in a wheelchair facing the robot. For each lower leg in turn (right, then left),
  cradle behind the calf, slide down behind the ankle and settle the foot onto the footplate,
  then move off.
landmarks:
  right knee: [0.55, 0.14, 0.50]
  left knee: [0.55, -0.14, 0.50]
  right calf: [0.60, 0.14, 0.30]
  left calf: [0.60, -0.14, 0.30]
  right ankle: [0.53, 0.14, 0.12]
  left ankle: [0.53, -0.14, 0.12]
  right foot: [0.45, 0.14, 0.06]
  left foot: [0.45, -0.14, 0.06]
waypoints:
  - {x: [0.30, 0.00, 0.60], v: 0.04, f: 0.0}
  - {x: [0.50, 0.32, 0.45], v: 0.04, f: 0.0}
  - {x: [0.62, 0.17, 0.31], v: 0.02, f: 5.0}
  - {x: [0.61, 0.15, 0.22], v: 0.02, f: 6.0}
  - {x: [0.57, 0.14, 0.12], v: 0.02, f: 6.0}
  - {x: [0.45, 0.14, 0.09], v: 0.02, f: 4.0}
  - {x: [0.40, 0.30, 0.25], v: 0.04, f: 0.0}
  - {x: [0.50, -0.32, 0.45], v: 0.04, f: 0.0}
  - {x: [0.62, -0.17, 0.31], v: 0.02, f: 5.0}
  - {x: [0.61, -0.15, 0.22], v: 0.02, f: 6.0}
  - {x: [0.57, -0.14, 0.12], v: 0.02, f: 6.0}
  - {x: [0.45, -0.14, 0.09], v: 0.02, f: 4.0}
  - {x: [0.40, -0.30, 0.25], v: 0.04, f: 0.0}
  - {x: [0.30, 0.00, 0.60], v: 0.04, f: 0.0}
