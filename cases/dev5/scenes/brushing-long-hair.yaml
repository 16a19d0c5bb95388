name: brushing-long-hair
description: >-
  Brush a seated person's long hair from behind: two strokes from the top of the head down the
  back of the head and the nape to the ends over the upper back, then one stroke down the left
  side past the left ear to the ends on the left shoulder.
frame:
  up: [0, 0, 1]
  left: [0, 1, 0]
  forward: [1, 0, 0]
landmarks:
  top of the head: [0.55, 0.0, 1.33]
  back of the head: [0.45, 0.0, 1.24]
  nape of the neck: [0.47, 0.0, 1.10]
  upper back: [0.44, 0.0, 0.95]
  forehead: [0.64, 0.0, 1.28]
  left ear: [0.55, 0.085, 1.21]
  right ear: [0.55, -0.085, 1.21]
  left shoulder: [0.52, 0.19, 1.02]
  right shoulder: [0.52, -0.19, 1.02]
waypoints:
- {x: [0.20, 0.0, 1.30], v: 0.05, f: 0.0}
- {x: [0.52, 0.0, 1.44], v: 0.04, f: 0.0}
- {x: [0.54, 0.0, 1.355], v: 0.03, f: 2.5}
- {x: [0.43, 0.0, 1.25], v: 0.03, f: 3.0}
- {x: [0.45, 0.0, 1.10], v: 0.03, f: 2.5}
- {x: [0.42, 0.0, 0.96], v: 0.03, f: 2.0}
- {x: [0.32, 0.0, 1.00], v: 0.04, f: 0.0}
- {x: [0.52, 0.0, 1.44], v: 0.05, f: 0.0}
- {x: [0.54, 0.0, 1.355], v: 0.03, f: 2.5}
- {x: [0.43, 0.0, 1.25], v: 0.03, f: 3.0}
- {x: [0.45, 0.0, 1.10], v: 0.03, f: 2.5}
- {x: [0.42, 0.0, 0.96], v: 0.03, f: 2.0}
- {x: [0.32, 0.0, 1.00], v: 0.04, f: 0.0}
- {x: [0.56, 0.13, 1.42], v: 0.04, f: 0.0}
- {x: [0.55, 0.10, 1.28], v: 0.03, f: 2.5}
- {x: [0.53, 0.11, 1.16], v: 0.03, f: 2.5}
- {x: [0.51, 0.17, 1.05], v: 0.03, f: 2.0}
- {x: [0.40, 0.25, 1.12], v: 0.04, f: 0.0}
- {x: [0.20, 0.0, 1.30], v: 0.05, f: 0.0}
