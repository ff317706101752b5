# How robust is the avoidance of one glass pane in a corridor? The pane is moved over the width
# of the corridor and 1-3 m ahead of the robot, turned by up to 30 degrees either way, and made of
# three glass types; the detectors crba (the paper), truth (ground truth) and none (no camera)
# drive every placement with each controller: the turn maneuver and the local planner.
# Run: glassbot sweep scenes/sweeps/corridor_pane.yaml --out out/sweeps/corridor --jobs 2
# Format: scenes/sweeps/README.md.
description: >-
  corridor_pane: pane centre 1-3 m ahead and anywhere across the 2.5 m corridor (its centre
  within 0.65 m of the axis, so it stays inside the walls), yaw within 30 degrees, clear, frosted
  or tinted glass; 20 s episodes towards a goal 6 m ahead.
scene: ../corridor_pane.yaml
detectors: [crba, truth, none, net]
controllers: [turn, planner]
sampling: {method: latin_hypercube, samples: 150, seed: 1}
episode: {max_time: 20, goal: [6.0, 0.0]}
parameters:
  # the base pane stands at x = 3.8, y = -0.35
  - {name: pane_x, object: glass_pane, field: x, range: [-2.8, -0.8]}
  - {name: pane_y, object: glass_pane, field: y, range: [-0.3, 1.0]}
  - {name: pane_yaw, object: glass_pane, field: yaw_deg, range: [-30, 30]}
  - name: glass
    material: clear_glass
    variants:
      - {label: clear, tint: [0.90, 0.97, 0.95], opacity: 0.12, refraction: 10, blur: 1.5}
      - {label: frosted, tint: [0.93, 0.95, 0.97], opacity: 0.35, refraction: 16, blur: 6}
      - {label: tinted, tint: [0.70, 0.86, 0.82], opacity: 0.22, refraction: 12, blur: 2}
