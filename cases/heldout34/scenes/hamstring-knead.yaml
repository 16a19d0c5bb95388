name: hamstring-knead
description: >-
  Person lying face down; knead the back of the left thigh just above the knee, glide up to just
  below the buttock and knead there, glide back down, knead above the knee again, then lift off.
landmarks:
  left ankle: [0.22, -0.12, 0.80]
  left calf: [0.42, -0.12, 0.84]
  left knee: [0.62, -0.12, 0.80]
  left hip: [1.02, -0.10, 0.84]
  right ankle: [0.22, 0.12, 0.80]
  right knee: [0.62, 0.12, 0.80]
  right hip: [1.02, 0.10, 0.84]
  lower back: [1.24, 0.0, 0.90]
waypoints:
  - {x: [0.75, -0.40, 1.15], v: 0.05, f: 0.0}
  - {x: [0.67, -0.13, 0.97], v: 0.04, f: 0.0}
  - {x: [0.665, -0.12, 0.85], v: 0.02, f: 4.0}
  - {x: [0.665, -0.10, 0.85], v: 0.02, f: 4.5}
  - {x: [0.665, -0.14, 0.85], v: 0.02, f: 4.5}
  - {x: [0.665, -0.10, 0.85], v: 0.02, f: 4.5}
  - {x: [0.82, -0.115, 0.88], v: 0.03, f: 5.0}
  - {x: [0.975, -0.105, 0.885], v: 0.02, f: 4.0}
  - {x: [0.975, -0.085, 0.885], v: 0.02, f: 4.5}
  - {x: [0.975, -0.125, 0.885], v: 0.02, f: 4.5}
  - {x: [0.975, -0.085, 0.885], v: 0.02, f: 4.5}
  - {x: [0.82, -0.115, 0.88], v: 0.03, f: 3.0}
  - {x: [0.665, -0.12, 0.85], v: 0.02, f: 4.0}
  - {x: [0.67, -0.13, 0.97], v: 0.04, f: 0.0}
  - {x: [0.70, -0.40, 1.10], v: 0.05, f: 0.0}
  - {x: [0.75, -0.40, 1.15], v: 0.05, f: 0.0}
