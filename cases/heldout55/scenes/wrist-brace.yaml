name: wrist-brace
description: Fasten the three hook-and-loop straps of a wrist brace on the left arm resting on a table (palm strap, wrist strap, forearm strap), pressing each strap down and smoothing it across.
landmarks:
  left fingers: [0.31, -0.16, 0.73]
  left hand: [0.39, -0.175, 0.74]
  left wrist: [0.48, -0.2, 0.745]
  left forearm: [0.61, -0.23, 0.75]
  left elbow: [0.74, -0.26, 0.76]
  left shoulder: [0.9, -0.22, 1.05]
  right hand: [0.4, 0.16, 0.74]
  right wrist: [0.49, 0.17, 0.745]
waypoints:
- {x: [0.3, -0.05, 0.95], v: 0.05, f: 0.0}
- {x: [0.39, -0.175, 0.85], v: 0.04, f: 0.0}
- {x: [0.39, -0.195, 0.775], v: 0.03, f: 4.0}
- {x: [0.39, -0.145, 0.775], v: 0.03, f: 4.0}
- {x: [0.4, -0.17, 0.86], v: 0.04, f: 0.0}
- {x: [0.48, -0.22, 0.78], v: 0.03, f: 5.0}
- {x: [0.48, -0.17, 0.78], v: 0.03, f: 5.0}
- {x: [0.5, -0.2, 0.87], v: 0.04, f: 0.0}
- {x: [0.61, -0.25, 0.79], v: 0.03, f: 5.0}
- {x: [0.61, -0.2, 0.79], v: 0.03, f: 5.0}
- {x: [0.62, -0.22, 0.88], v: 0.04, f: 0.0}
- {x: [0.45, -0.05, 0.98], v: 0.05, f: 0.0}
- {x: [0.3, -0.05, 0.95], v: 0.05, f: 0.0}
