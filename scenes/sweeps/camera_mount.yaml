# Where must the camera sit for Algorithm 1 to work? Its bottom row, which triggers the turn,
# sees the floor from a band of distances that the mount height and pitch fix (at 0.35 m and
# 15 degrees down, the shipped scenes' mount, from 0.44 to 0.81 m): the band decides how early
# the robot turns and whether glass there still has floor beside it to be compared with. The
# corridor pane at two depths and three lateral places, in three glass types, seen from 15
# mounts; crba and truth drive every one (turn maneuver).
# Run: glassbot sweep scenes/sweeps/camera_mount.yaml --out out/sweeps/camera_mount --jobs 2
# Format: scenes/sweeps/README.md.
description: >-
  camera_mount: the corridor pane 2.0 or 2.8 m ahead, on the left, middle or right of the
  lane, clear, frosted or tinted; camera pitch 0-25 degrees down and height 0.35-0.9 m;
  20 s episodes towards a goal 6 m ahead.
scene: ../corridor_pane.yaml
detectors: [crba, truth]
controllers: [turn]
sampling: {method: grid, seed: 3}
episode: {max_time: 20, goal: [6.0, 0.0]}
heatmap: [pitch, mount_height]
parameters:
  - {name: pitch, robot: camera, field: pitch, values: [0, 5, 10, 15, 25]}
  - {name: mount_height, robot: camera, field: mount_height, values: [0.35, 0.6, 0.9]}
  # the base pane stands at x = 3.8, y = -0.35
  - {name: pane_x, object: glass_pane, field: x, values: [-1.8, -1.0]}
  - {name: pane_y, object: glass_pane, field: y, values: [-0.3, 0.35, 1.0]}
  - name: glass
    material: clear_glass
    variants:
      - {label: clear, tint: [0.90, 0.97, 0.95], opacity: 0.12, refraction: 10, blur: 1.5}
      - {label: frosted, tint: [0.93, 0.95, 0.97], opacity: 0.35, refraction: 16, blur: 6}
      - {label: tinted, tint: [0.70, 0.86, 0.82], opacity: 0.22, refraction: 12, blur: 2}
