# A small, fast sweep for the tests: the corridor pane moved sideways and turned, two
# detectors with the turn maneuver, 3 s episodes at 64x48.
description: test sweep, 6 samples x 2 detectors
scene: ../../../scenes/corridor_pane.yaml
detectors: [truth, none]
controllers: [turn]
sampling: {method: grid, seed: 3}
episode: {max_time: 3, width: 64, height: 48, goal: [4.0, 0.0]}
parameters:
  - {name: pane_x, object: glass_pane, field: x, range: [-2.6, -2.2], steps: 3}
  - {name: pane_yaw, object: glass_pane, field: yaw_deg, values: [0, 20]}
