name: elbow-cream
description: >-
  Seated at a table with both forearms resting on it, the person has moisturiser rubbed into
  each elbow (small circles) and stroked down the forearm to the wrist and back: left arm first,
  then across to the right arm.
landmarks:
  left wrist: [0.48, -0.22, 0.76]
  left forearm: [0.61, -0.22, 0.77]
  left elbow: [0.74, -0.22, 0.77]
  left upper arm: [0.80, -0.21, 0.93]
  left shoulder: [0.86, -0.20, 1.08]
  right wrist: [0.48, 0.22, 0.76]
  right forearm: [0.61, 0.22, 0.77]
  right elbow: [0.74, 0.22, 0.77]
  right upper arm: [0.80, 0.21, 0.93]
  right shoulder: [0.86, 0.20, 1.08]
waypoints:
  # approach the left arm
  - {x: [0.30, 0.00, 1.00], v: 0.05, f: 0.0}
  - {x: [0.55, -0.20, 0.93], v: 0.04, f: 0.0}
  # circles on the left elbow
  - {x: [0.76, -0.22, 0.80], v: 0.03, f: 5.0}
  - {x: [0.74, -0.20, 0.80], v: 0.03, f: 5.0}
  - {x: [0.72, -0.22, 0.80], v: 0.03, f: 5.0}
  - {x: [0.74, -0.24, 0.80], v: 0.03, f: 5.0}
  - {x: [0.76, -0.22, 0.80], v: 0.03, f: 5.0}
  # down the left forearm to the wrist and back up
  - {x: [0.61, -0.22, 0.795], v: 0.03, f: 4.0}
  - {x: [0.50, -0.22, 0.785], v: 0.03, f: 3.0}
  - {x: [0.61, -0.22, 0.795], v: 0.03, f: 4.0}
  - {x: [0.73, -0.22, 0.80], v: 0.03, f: 5.0}
  # lift off and go across to the right arm
  - {x: [0.66, -0.22, 0.93], v: 0.04, f: 0.0}
  - {x: [0.60, 0.00, 0.97], v: 0.05, f: 0.0}
  - {x: [0.55, 0.20, 0.93], v: 0.04, f: 0.0}
  # circles on the right elbow
  - {x: [0.76, 0.22, 0.80], v: 0.03, f: 5.0}
  - {x: [0.74, 0.24, 0.80], v: 0.03, f: 5.0}
  - {x: [0.72, 0.22, 0.80], v: 0.03, f: 5.0}
  - {x: [0.74, 0.20, 0.80], v: 0.03, f: 5.0}
  - {x: [0.76, 0.22, 0.80], v: 0.03, f: 5.0}
  # down the right forearm to the wrist and back up
  - {x: [0.61, 0.22, 0.795], v: 0.03, f: 4.0}
  - {x: [0.50, 0.22, 0.785], v: 0.03, f: 3.0}
  - {x: [0.61, 0.22, 0.795], v: 0.03, f: 4.0}
  - {x: [0.73, 0.22, 0.80], v: 0.03, f: 5.0}
  # lift off and retreat
  - {x: [0.66, 0.22, 0.93], v: 0.04, f: 0.0}
  - {x: [0.45, 0.10, 1.00], v: 0.05, f: 0.0}
  - {x: [0.30, 0.00, 1.00], v: 0.05, f: 0.0}
