# cases/dev4: held-back set, never tune on it (see README.md)
# Speaker sits on the sofa facing the TV unit; the robot's base is turned 125 degrees from the
# speaker. forward = toward the wall behind the unit (away from the speaker), back = toward the
# speaker (the unit's front edge), left/right = the speaker's.
name: tv-unit-dusting
description: "Dust the top of a low TV unit with a duster: along the front edge from the left end past the photo frame and the remote control, then back along the rear past the reading glasses, the sound bar and the left speaker."
frame:
  up: [0, 0, 1]
  left: [0.8192, -0.5736, 0]
  forward: [-0.5736, -0.8192, 0]
landmarks:
  sound bar: [0.544, 0.005, 0.59]
  left speaker: [1.019, -0.292, 0.6]
  photo frame: [0.955, 0.035, 0.6]
  remote control: [0.505, 0.386, 0.56]
  reading glasses: [0.233, 0.381, 0.57]
waypoints:
- {x: [0.922, 0.546, 0.9], v: 0.05, f: 0.0}
- {x: [1.223, -0.105, 0.65], v: 0.05, f: 0.0}
- {x: [1.223, -0.105, 0.55], v: 0.04, f: 1.5}
- {x: [1.027, 0.033, 0.55], v: 0.04, f: 1.5}
- {x: [0.879, 0.136, 0.55], v: 0.04, f: 1.5}
- {x: [0.716, 0.251, 0.55], v: 0.04, f: 1.5}
- {x: [0.568, 0.354, 0.55], v: 0.04, f: 1.5}
- {x: [0.453, 0.434, 0.55], v: 0.04, f: 1.5}
- {x: [0.208, 0.606, 0.55], v: 0.04, f: 1.5}
- {x: [0.086, 0.398, 0.55], v: 0.04, f: 1.5}
- {x: [0.201, 0.318, 0.55], v: 0.04, f: 1.5}
- {x: [0.414, 0.169, 0.55], v: 0.04, f: 1.5}
- {x: [0.529, 0.089, 0.55], v: 0.04, f: 1.5}
- {x: [0.627, 0.02, 0.55], v: 0.04, f: 1.5}
- {x: [0.775, -0.083, 0.55], v: 0.04, f: 1.5}
- {x: [0.979, -0.227, 0.55], v: 0.04, f: 1.5}
- {x: [0.979, -0.227, 0.7], v: 0.05, f: 0.0}
- {x: [0.922, 0.546, 0.9], v: 0.05, f: 0.0}
