# cases/dev4: held-back set, never tune on it (see README.md)
# Speaker stands (or sits in a wheelchair) at the front edge of the sink, facing the wall;
# the robot's base is turned 35 degrees from the speaker. forward = toward the wall (away from
# the speaker), back = toward the speaker, left/right = the speaker's.
name: sink-surround
description: "Wipe the bathroom sink surround with a damp cloth: up the left side past the denture pot and toothbrush cup, along behind the basin past the mixer tap, down the right side past the nail brush and the hand soap."
frame:
  up: [0, 0, 1]
  left: [-0.5736, 0.8192, 0]
  forward: [0.8192, 0.5736, 0]
landmarks:
  mixer tap: [0.769, 0.108, 0.91]
  toothbrush cup: [0.532, 0.394, 0.91]
  denture pot: [0.294, 0.228, 0.9]
  nail brush: [0.956, -0.212, 0.88]
  hand soap: [0.727, -0.373, 0.91]
waypoints:
- {x: [0.236, -0.265, 1.16], v: 0.04, f: 0.0}
- {x: [0.161, 0.244, 0.98], v: 0.04, f: 0.0}
- {x: [0.161, 0.244, 0.86], v: 0.03, f: 4.0}
- {x: [0.24, 0.287, 0.86], v: 0.03, f: 4.0}
- {x: [0.363, 0.373, 0.86], v: 0.03, f: 4.0}
- {x: [0.486, 0.46, 0.86], v: 0.03, f: 4.0}
- {x: [0.656, 0.322, 0.86], v: 0.03, f: 4.0}
- {x: [0.753, 0.183, 0.86], v: 0.03, f: 4.0}
- {x: [0.833, 0.068, 0.86], v: 0.03, f: 4.0}
- {x: [0.931, -0.071, 0.86], v: 0.03, f: 4.0}
- {x: [1.002, -0.278, 0.86], v: 0.03, f: 4.0}
- {x: [0.879, -0.364, 0.86], v: 0.03, f: 4.0}
- {x: [0.759, -0.436, 0.86], v: 0.03, f: 4.0}
- {x: [0.688, -0.51, 0.86], v: 0.03, f: 4.0}
- {x: [0.688, -0.51, 0.98], v: 0.04, f: 0.0}
- {x: [0.236, -0.265, 1.16], v: 0.04, f: 0.0}
