# Control for two_panes_gap.yaml: the same layout, names and lights, with opaque panels (a
# painted board and a wooden screen) instead of acrylic. Format: scenes/README.md.
description: >-
  The layout of two_panes_gap with both panels opaque: a grey painted board on the right (3.2 m
  ahead, blocking the straight path) and a wooden screen on the left 1.2 m further on, same sizes
  and poses, on the same feet. No pixel is transparent, so the detector should highlight nothing on
  them.

materials:
  - {name: carpet, texture: {kind: carpet, scale: 0.5, color_a: [0.32, 0.35, 0.42], color_b: [0.18, 0.20, 0.26], seed: 4}, specular: 0.02, shininess: 4}
  - {name: wall_brick, texture: {kind: brick, scale: 0.5, color_a: [0.55, 0.27, 0.19], color_b: [0.76, 0.73, 0.68], seed: 5}, specular: 0.05}
  - {name: wall_paint, texture: {kind: stripes, scale: 0.5, color_a: [0.88, 0.86, 0.80], color_b: [0.62, 0.52, 0.40], seed: 6}, specular: 0.1}
  - {name: poster_a, texture: {kind: poster, scale: 1.0, seed: 31}, specular: 0.3, shininess: 30}
  - {name: poster_b, texture: {kind: poster, scale: 1.1, seed: 47}, specular: 0.3, shininess: 30}
  - {name: foot_chrome, color: [0.62, 0.63, 0.65], specular: 0.7, shininess: 80}
  - {name: board_paint, color: [0.62, 0.64, 0.66], specular: 0.25, shininess: 24}
  - {name: screen_wood, texture: {kind: wood, scale: 0.4, color_a: [0.62, 0.45, 0.28], color_b: [0.42, 0.29, 0.17], seed: 8}, specular: 0.2, shininess: 20}

floor: {material: carpet, size: [12, 3.7], center: [4.25, 0.5]}

walls:   # the hall spans y in [-1.25, 2.25]
  - {name: wall_left, from: [-1.6, 2.3], to: [10.1, 2.3], material: wall_paint}
  - {name: wall_right, from: [-1.6, -1.3], to: [10.1, -1.3], material: wall_paint}
  - {name: wall_back, from: [-1.55, -1.25], to: [-1.55, 2.25], material: wall_paint}
  - {name: wall_end, from: [10.05, -1.25], to: [10.05, 2.25], material: wall_brick}

objects:
  - name: obstacle_right
    shape: pane
    width: 1.15
    height: 1.3
    thickness: 0.015
    pose: {xyz: [3.2, -0.375, 0.65]}   # y in [-0.95, 0.2]
    material: board_paint
    clamps: {count: 2, edges: bottom, length: 0.05, depth: 0.3, height: 0.04, inset: 0.15, material: foot_chrome}   # two feet
  - name: obstacle_left
    shape: pane
    width: 1.0
    height: 1.3
    thickness: 0.015
    pose: {xyz: [4.4, 1.45, 0.65]}     # y in [0.95, 1.95]
    material: screen_wood
    clamps: {count: 2, edges: bottom, length: 0.05, depth: 0.3, height: 0.04, inset: 0.15, material: foot_chrome}   # two feet
  - {name: poster_end_a, shape: box, size: [0.01, 1.0, 0.8], pose: {xyz: [9.995, -0.3, 1.0]}, material: poster_a, role: structure, physics: none}
  - {name: poster_end_b, shape: box, size: [0.01, 1.1, 0.8], pose: {xyz: [9.995, 1.3, 1.1]}, material: poster_b, role: structure, physics: none}
  - {name: poster_left, shape: box, size: [1.0, 0.01, 0.7], pose: {xyz: [6.0, 2.245, 1.2]}, material: poster_a, role: structure, physics: none}
  - {name: poster_right, shape: box, size: [1.1, 0.01, 0.8], pose: {xyz: [5.0, -1.245, 1.1]}, material: poster_b, role: structure, physics: none}

lights:
  - {type: point, position: [1.0, 0.5, 2.4], intensity: 0.5}
  - {type: point, position: [4.5, 0.5, 2.4], intensity: 0.5}
  - {type: point, position: [8.0, 0.5, 2.4], intensity: 0.5}
  - {type: point, position: [-1.2, 0.3, 1.0], intensity: 0.4}   # behind the robot: highlights on both panels
  - {type: directional, direction: [0.3, -0.4, -1.0], color: [1.0, 0.97, 0.92], intensity: 0.35}  # overhead fill

ambient: [0.28, 0.28, 0.28]
sky: [0.80, 0.82, 0.85]

robot:
  start: {x: 0.0, y: 0.0, yaw: 0}
  range_sensor: {}   # a laser scanner: keeps it off the walls, blind to the glass
  camera: {width: 320, height: 240, hfov: 60, mount_height: 0.35, pitch: 15, rate: 10}

goal: {position: [7.5, 0.5], radius: 0.3}
time_limit: 60
