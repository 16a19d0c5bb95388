name: piano-top
description: 'Dust the top of an upright piano in two passes around a metronome, a photo frame, a candle holder and a pile of sheet music. The speaker stands in front of the piano facing +y, so the frame is turned 90 degrees about z: forward is +y and left is -x.'
frame:
  up: [0, 0, 1]
  down: [0, 0, -1]
  forward: [0, 1, 0]
  back: [0, -1, 0]
  left: [-1, 0, 0]
  right: [1, 0, 0]
landmarks:
  metronome: [-0.240, 0.660, 1.280]
  photo frame: [0.030, 0.730, 1.290]
  candle holder: [0.260, 0.630, 1.280]
  sheet music: [-0.020, 0.570, 1.260]
waypoints:
  - {x: [0.000, 0.250, 1.500], v: 0.04, f: 0.0}
  - {x: [-0.300, 0.500, 1.420], v: 0.04, f: 0.0}
  - {x: [-0.320, 0.600, 1.360], v: 0.04, f: 0.0}
  - {x: [-0.300, 0.600, 1.250], v: 0.03, f: 4.0}
  - {x: [-0.180, 0.600, 1.250], v: 0.03, f: 4.0}
  - {x: [-0.060, 0.600, 1.250], v: 0.03, f: 4.0}
  - {x: [0.060, 0.600, 1.250], v: 0.03, f: 4.0}
  - {x: [0.180, 0.600, 1.250], v: 0.03, f: 4.0}
  - {x: [0.300, 0.600, 1.250], v: 0.03, f: 4.0}
  - {x: [0.300, 0.700, 1.250], v: 0.03, f: 4.0}
  - {x: [0.180, 0.700, 1.250], v: 0.03, f: 4.0}
  - {x: [0.060, 0.700, 1.250], v: 0.03, f: 4.0}
  - {x: [-0.060, 0.700, 1.250], v: 0.03, f: 4.0}
  - {x: [-0.180, 0.700, 1.250], v: 0.03, f: 4.0}
  - {x: [-0.300, 0.700, 1.250], v: 0.03, f: 4.0}
  - {x: [-0.320, 0.720, 1.370], v: 0.04, f: 0.0}
  - {x: [-0.100, 0.450, 1.450], v: 0.04, f: 0.0}
  - {x: [0.000, 0.250, 1.500], v: 0.04, f: 0.0}
