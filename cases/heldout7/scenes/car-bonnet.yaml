name: car-bonnet
description: 'Wash the bonnet of a car in three sideways strokes around the bonnet badge, bird droppings, a spot of tree sap and up to the windscreen wipers. The car is parked at 45 degrees to the robot: the frame is turned 45 degrees about z, forward (toward the windscreen) is [0.707, 0.707, 0] and left is [-0.707, 0.707, 0].'
frame:
  up: [0, 0, 1]
  down: [0, 0, -1]
  forward: [0.7071, 0.7071, 0]
  back: [-0.7071, -0.7071, 0]
  left: [-0.7071, 0.7071, 0]
  right: [0.7071, -0.7071, 0]
landmarks:
  bonnet badge: [0.416, -0.184, 0.870]
  windscreen wipers: [0.819, 0.219, 0.890]
  bird droppings: [0.452, 0.148, 0.860]
  tree sap: [0.798, -0.113, 0.860]
waypoints:
  - {x: [0.211, -0.389, 1.100], v: 0.05, f: 0.0}
  - {x: [0.261, 0.028, 0.980], v: 0.05, f: 0.0}
  - {x: [0.289, 0.028, 0.850], v: 0.04, f: 6.0}
  - {x: [0.374, -0.057, 0.850], v: 0.04, f: 6.0}
  - {x: [0.459, -0.141, 0.850], v: 0.04, f: 6.0}
  - {x: [0.543, -0.226, 0.850], v: 0.04, f: 6.0}
  - {x: [0.628, -0.311, 0.850], v: 0.04, f: 6.0}
  - {x: [0.784, -0.156, 0.850], v: 0.04, f: 6.0}
  - {x: [0.699, -0.071, 0.850], v: 0.04, f: 6.0}
  - {x: [0.614, 0.014, 0.850], v: 0.04, f: 6.0}
  - {x: [0.529, 0.099, 0.850], v: 0.04, f: 6.0}
  - {x: [0.444, 0.184, 0.850], v: 0.04, f: 6.0}
  - {x: [0.600, 0.339, 0.850], v: 0.04, f: 6.0}
  - {x: [0.685, 0.255, 0.850], v: 0.04, f: 6.0}
  - {x: [0.770, 0.170, 0.850], v: 0.04, f: 6.0}
  - {x: [0.855, 0.085, 0.850], v: 0.04, f: 6.0}
  - {x: [0.939, 0.000, 0.850], v: 0.04, f: 6.0}
  - {x: [0.954, -0.014, 1.000], v: 0.05, f: 0.0}
  - {x: [0.211, -0.389, 1.100], v: 0.05, f: 0.0}
