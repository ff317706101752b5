# Two staggered panels with a gap between them (the paper's Fig. 1(a)): the pair is moved across
# the hall and 1-3 m ahead, each panel turned by up to 30 degrees, in three glass types;
# the detectors crba, truth (ground truth) and none (no camera) drive every placement with each
# controller: the turn maneuver and the local planner.
# Run: glassbot sweep scenes/sweeps/two_panes_gap.yaml --out out/sweeps/two_panes --jobs 2
# Format: scenes/sweeps/README.md.
description: >-
  two_panes_gap: the front panel 1-3 m ahead, the pair shifted up to 0.3 m either way across
  the 3.5 m hall (both stay inside the walls), each panel's yaw within 30 degrees, clear,
  frosted or tinted acrylic; 20 s episodes towards a goal 6.5 m ahead.
scene: ../two_panes_gap.yaml
detectors: [crba, truth, none, net]
controllers: [turn, planner]
sampling: {method: latin_hypercube, samples: 150, seed: 2}
episode: {max_time: 20, goal: [6.5, 0.5]}
parameters:
  # the base panels stand at x = 3.2 (right) and 4.4 (left)
  - {name: pair_x, object: [obstacle_right, obstacle_left], field: x, range: [-2.2, -0.2]}
  - {name: pair_y, object: [obstacle_right, obstacle_left], field: y, range: [-0.3, 0.3]}
  - {name: yaw, object: [obstacle_right, obstacle_left], field: yaw_deg, range: [-30, 30]}
  - name: glass
    material: [acrylic_blue, acrylic_green]
    variants:
      - {label: clear, tint: [0.90, 0.96, 0.98], opacity: 0.12, refraction: 10, blur: 1.5}
      - {label: frosted, tint: [0.85, 0.92, 0.98], opacity: 0.25, refraction: 14, blur: 3.0}
      - {label: tinted, tint: [0.70, 0.80, 0.95], opacity: 0.30, refraction: 14, blur: 2.5}
