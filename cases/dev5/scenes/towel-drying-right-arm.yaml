name: towel-drying-right-arm
description: >-
  Towel-dry the right arm after a wash, resting out to the side on a padded armrest: two passes
  pressing from the back of the hand up the forearm and over the elbow into the armpit, then a
  pat-dry in the armpit and over the top of the right shoulder.
landmarks:
  right hand: [0.60, -0.50, 0.86]
  right wrist: [0.62, -0.41, 0.87]
  right forearm: [0.64, -0.28, 0.88]
  right elbow: [0.66, -0.14, 0.90]
  right armpit: [0.72, 0.08, 0.99]
  right shoulder: [0.74, 0.14, 1.11]
  left hand: [0.58, 0.40, 0.72]
  left shoulder: [0.74, 0.54, 1.11]
  chin: [0.80, 0.34, 1.30]
waypoints:
- {x: [0.35, 0.0, 1.05], v: 0.05, f: 0.0}
- {x: [0.58, -0.50, 0.97], v: 0.04, f: 0.0}
- {x: [0.60, -0.50, 0.89], v: 0.03, f: 4.0}
- {x: [0.62, -0.41, 0.90], v: 0.03, f: 4.0}
- {x: [0.64, -0.28, 0.91], v: 0.03, f: 4.0}
- {x: [0.66, -0.14, 0.93], v: 0.03, f: 4.0}
- {x: [0.72, 0.06, 1.01], v: 0.02, f: 3.0}
- {x: [0.66, -0.04, 1.13], v: 0.04, f: 0.0}
- {x: [0.58, -0.50, 0.97], v: 0.05, f: 0.0}
- {x: [0.60, -0.50, 0.89], v: 0.03, f: 4.0}
- {x: [0.62, -0.41, 0.90], v: 0.03, f: 4.0}
- {x: [0.64, -0.28, 0.91], v: 0.03, f: 4.0}
- {x: [0.66, -0.14, 0.93], v: 0.03, f: 4.0}
- {x: [0.72, 0.06, 1.01], v: 0.02, f: 3.0}
- {x: [0.73, 0.10, 0.98], v: 0.02, f: 5.0}
- {x: [0.74, 0.15, 1.14], v: 0.03, f: 4.0}
- {x: [0.68, 0.02, 1.24], v: 0.04, f: 0.0}
- {x: [0.35, 0.0, 1.05], v: 0.05, f: 0.0}
