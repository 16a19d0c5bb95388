# A robot wipes the countertop of a cinema snack kiosk between the things standing on it.
name: cinema-snack-kiosk
description: A robot wipes the countertop of a cinema snack kiosk between the things standing on it.
frame:
  up: [0, 0, 1]
  left: [-0.766, -0.643, 0.0]
  forward: [-0.643, 0.766, 0.0]
landmarks:
  popcorn machine: [0.107, -0.485, 0.94]
  till: [0.578, -0.129, 0.94]
  card machine: [0.651, -0.433, 0.93]
  napkin holder: [0.314, -0.716, 0.93]
  straw dispenser: [0.326, -0.497, 0.94]
  sauce bottles: [0.351, -0.293, 0.94]
  paper cups: [0.103, -0.683, 0.94]
waypoints:
- x: [0.064, -0.077, 1.15]
  v: 0.05
  f: 0
- x: [0.404, -0.248, 1.1]
  v: 0.05
  f: 0
- x: [0.699, -0.366, 1.02]
  v: 0.05
  f: 0
- x: [0.699, -0.366, 0.9]
  v: 0.04
  f: 5.0
- x: [0.584, -0.463, 0.9]
  v: 0.04
  f: 5.0
- x: [0.469, -0.559, 0.9]
  v: 0.04
  f: 5.0
- x: [0.354, -0.656, 0.9]
  v: 0.04
  f: 5.0
- x: [0.239, -0.752, 0.9]
  v: 0.04
  f: 5.0
- x: [0.149, -0.645, 0.9]
  v: 0.04
  f: 5.0
- x: [0.264, -0.548, 0.9]
  v: 0.04
  f: 5.0
- x: [0.379, -0.452, 0.9]
  v: 0.04
  f: 5.0
- x: [0.494, -0.356, 0.9]
  v: 0.04
  f: 5.0
- x: [0.609, -0.259, 0.9]
  v: 0.04
  f: 5.0
- x: [0.519, -0.152, 0.9]
  v: 0.04
  f: 5.0
- x: [0.404, -0.248, 0.9]
  v: 0.04
  f: 5.0
- x: [0.289, -0.345, 0.9]
  v: 0.04
  f: 5.0
- x: [0.174, -0.441, 0.9]
  v: 0.04
  f: 5.0
- x: [0.059, -0.538, 0.9]
  v: 0.04
  f: 5.0
- x: [0.059, -0.538, 1.04]
  v: 0.05
  f: 0
- x: [0.046, -0.288, 1.12]
  v: 0.05
  f: 0
- x: [0.064, -0.077, 1.15]
  v: 0.05
  f: 0
