# cases/heldout4: held-back set, never tune on it (see README.md)
name: desk-wiping
description: 'Wipe a desk in two rows: in front of the keyboard, then between the keyboard and the computer monitor, around a desk lamp and a water glass. The speaker sits at the desk facing +x.'
frame:
  forward: [1, 0, 0]
  left: [0, 1, 0]
  up: [0, 0, 1]
landmarks:
  computer monitor: [0.73, 0.0, 0.78]
  keyboard: [0.47, 0.0, 0.76]
  desk lamp: [0.7, 0.36, 0.78]
  water glass: [0.44, -0.34, 0.79]
waypoints:
- x: [0.25, 0.0, 0.95]
  v: 0.05
  f: 0.0
- x: [0.38, 0.36, 0.85]
  v: 0.05
  f: 0.0
- x: [0.38, 0.36, 0.745]
  v: 0.04
  f: 5.0
- x: [0.38, 0.18, 0.745]
  v: 0.04
  f: 5.0
- x: [0.38, 0.0, 0.745]
  v: 0.04
  f: 5.0
- x: [0.38, -0.18, 0.745]
  v: 0.04
  f: 5.0
- x: [0.38, -0.36, 0.745]
  v: 0.04
  f: 5.0
- x: [0.64, -0.36, 0.745]
  v: 0.04
  f: 5.0
- x: [0.64, -0.18, 0.745]
  v: 0.04
  f: 5.0
- x: [0.64, 0.0, 0.745]
  v: 0.04
  f: 5.0
- x: [0.64, 0.18, 0.745]
  v: 0.04
  f: 5.0
- x: [0.64, 0.36, 0.745]
  v: 0.04
  f: 5.0
- x: [0.6, 0.3, 0.9]
  v: 0.05
  f: 0.0
- x: [0.25, 0.0, 0.95]
  v: 0.05
  f: 0.0
