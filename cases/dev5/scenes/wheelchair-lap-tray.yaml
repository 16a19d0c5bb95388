# cases/dev5 scene (writer C): a wheelchair user's lap tray, wiped in three passes; frame turned 210 degrees about up
name: wheelchair-lap-tray
description: Wipe the wheelchair lap tray in three passes around a phone, a beaker and other things on it.
frame:
  up: [0, 0, 1]
  left: [0.5, -0.866, 0.0]
  forward: [-0.866, -0.5, 0.0]
landmarks:
  phone: [0.869, 0.23, 0.71]
  hand wipes: [0.777, 0.61, 0.715]
  joystick: [0.574, 0.66, 0.75]
  drinking beaker: [0.69, 0.3, 0.74]
  reacher grabber: [0.858, -0.03, 0.71]
  pill pot: [0.696, 0.049, 0.725]
waypoints:
  - {x: [0.4, 0.05, 0.95], v: 0.05, f: 0.0}
  - {x: [0.996, 0.13, 0.82], v: 0.05, f: 0.0}
  - {x: [0.996, 0.13, 0.7], v: 0.03, f: 4.0}
  - {x: [0.921, 0.26, 0.7], v: 0.03, f: 4.0}
  - {x: [0.846, 0.39, 0.7], v: 0.03, f: 4.0}
  - {x: [0.771, 0.52, 0.7], v: 0.03, f: 4.0}
  - {x: [0.696, 0.65, 0.7], v: 0.03, f: 4.0}
  - {x: [0.592, 0.59, 0.7], v: 0.03, f: 4.0}
  - {x: [0.667, 0.46, 0.7], v: 0.03, f: 4.0}
  - {x: [0.742, 0.33, 0.7], v: 0.03, f: 4.0}
  - {x: [0.817, 0.2, 0.7], v: 0.03, f: 4.0}
  - {x: [0.892, 0.07, 0.7], v: 0.03, f: 4.0}
  - {x: [0.788, 0.01, 0.7], v: 0.03, f: 4.0}
  - {x: [0.713, 0.14, 0.7], v: 0.03, f: 4.0}
  - {x: [0.638, 0.27, 0.7], v: 0.03, f: 4.0}
  - {x: [0.563, 0.4, 0.7], v: 0.03, f: 4.0}
  - {x: [0.488, 0.53, 0.7], v: 0.03, f: 4.0}
  - {x: [0.488, 0.53, 0.82], v: 0.05, f: 0.0}
  - {x: [0.4, 0.05, 0.95], v: 0.05, f: 0.0}
