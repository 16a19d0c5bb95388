# cases/heldout54: held-back set, never tune on it (see README.md)
name: chest-strap
description: 'Fit a heart-rate chest strap on a seated person: press the sensor onto the centre of the chest, smooth the strap along each side, then withdraw.'
landmarks:
  breastbone: [0.63, 0.0, 1.08]
  left ribs: [0.7, -0.16, 1.02]
  right ribs: [0.7, 0.16, 1.02]
  belly button: [0.66, 0.0, 0.86]
  neck: [0.72, 0.0, 1.36]
waypoints:
  - {t: 0.0, x: [0.35, 0.0, 1.15], v: 0.04, f: 0.0}
  - {t: 3.95, x: [0.5, 0.0, 1.1], v: 0.04, f: 0.0}
  - {t: 8.56, x: [0.625, 0.0, 1.08], v: 0.015, f: 3.0}
  - {t: 13.56, x: [0.625, 0.0, 1.08], v: 0.015, f: 4.0}
  - {t: 23.75, x: [0.69, -0.155, 1.02], v: 0.02, f: 2.0}
  - {t: 32.68, x: [0.625, 0.0, 1.08], v: 0.02, f: 3.0}
  - {t: 41.6, x: [0.69, 0.155, 1.02], v: 0.02, f: 2.0}
  - {t: 50.52, x: [0.625, 0.0, 1.08], v: 0.02, f: 3.0}
  - {t: 54.09, x: [0.52, 0.0, 1.1], v: 0.04, f: 0.0}
  - {t: 57.62, x: [0.42, 0.0, 1.2], v: 0.04, f: 0.0}
  - {t: 59.77, x: [0.35, 0.0, 1.15], v: 0.04, f: 0.0}
