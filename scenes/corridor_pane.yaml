# A freestanding glass pane in an office corridor, standing in a floor channel across the straight
# path to the goal; 1 m of free floor remains on its left (+y). Format: scenes/README.md.
description: >-
  Glass pane (1.2 m wide, 1.4 m tall) in a steel floor channel, standing across the robot's
  straight path 3.8 m ahead in a 2.5 m wide corridor; pass on the left. Tiled floor, brick and painted walls with posters so the
  pane has texture behind it; a lamp behind the robot puts a highlight on the pane from the start.

materials:
  - {name: floor_tiles, texture: {kind: tiles, scale: 0.6, color_a: [0.52, 0.51, 0.48], color_b: [0.28, 0.27, 0.26], seed: 1}, specular: 0.35, shininess: 40}
  - {name: wall_brick, texture: {kind: brick, scale: 0.5, color_a: [0.52, 0.24, 0.17], color_b: [0.74, 0.71, 0.66], seed: 2}, specular: 0.05}
  - {name: wall_paint, texture: {kind: stripes, scale: 0.4, color_a: [0.86, 0.84, 0.79], color_b: [0.50, 0.58, 0.68], seed: 3}, specular: 0.1}
  - {name: poster_travel, texture: {kind: poster, scale: 1.0, seed: 11}, specular: 0.3, shininess: 30}
  - {name: poster_chart, texture: {kind: poster, scale: 1.2, seed: 23}, specular: 0.3, shininess: 30}
  - {name: brushed_steel, color: [0.56, 0.57, 0.58], specular: 0.55, shininess: 50}
  - name: clear_glass
    type: glass
    tint: [0.90, 0.97, 0.95]
    opacity: 0.12
    ior: 1.52
    refraction: 10
    blur: 1.5
    specular: 1.0
    shininess: 400
    manifestation: {kind: band, heights: [1.1], band: 0.06, color: [0.85, 0.86, 0.88]}
    dirt: {dust: 0.08, seed: 3}

floor: {material: floor_tiles, size: [12, 2.7], center: [4.25, 0]}

walls:
  - {name: wall_left, from: [-1.6, 1.3], to: [10.1, 1.3], material: wall_brick}
  - {name: wall_right, from: [-1.6, -1.3], to: [10.1, -1.3], material: wall_paint}
  - {name: wall_back, from: [-1.55, -1.25], to: [-1.55, 1.25], material: wall_paint}
  - {name: wall_end, from: [10.05, -1.25], to: [10.05, 1.25], material: wall_paint}

objects:
  - name: glass_pane
    shape: pane
    width: 1.2
    height: 1.4
    thickness: 0.012
    pose: {xyz: [3.8, -0.35, 0.7]}   # spans y in [-0.95, 0.25]; the gap on the left is 1.0 m
    material: clear_glass
    # a free-standing partition screen: its foot stands in a steel floor channel 4 cm deep
    floor_channel: {height: 0.05, depth: 0.04, material: brushed_steel}
  # posters (thin boxes on the walls' inner faces: y = +-1.25, x = 10.0): background, no physics
  - {name: poster_end, shape: box, size: [0.01, 1.2, 0.9], pose: {xyz: [9.995, -0.2, 1.0]}, material: poster_chart, role: structure, physics: none}
  - {name: poster_left, shape: box, size: [1.0, 0.01, 0.7], pose: {xyz: [5.5, 1.245, 1.2]}, material: poster_travel, role: structure, physics: none}
  - {name: poster_right, shape: box, size: [0.9, 0.01, 0.7], pose: {xyz: [6.8, -1.245, 1.1]}, material: poster_chart, role: structure, physics: none}

lights:
  - {type: point, position: [1.0, 0.0, 2.4], intensity: 0.5}   # ceiling lamps
  - {type: point, position: [4.5, 0.0, 2.4], intensity: 0.5}
  - {type: point, position: [8.0, 0.0, 2.4], intensity: 0.5}
  - {type: point, position: [-1.2, -0.5, 1.0], intensity: 0.4} # lamp behind the robot: mirror highlight on the pane
  - {type: directional, direction: [0.3, -0.4, -1.0], color: [1.0, 0.97, 0.92], intensity: 0.35}  # overhead fill

ambient: [0.28, 0.28, 0.28]
sky: [0.80, 0.82, 0.85]

robot:
  start: {x: 0.0, y: 0.0, yaw: 0}
  range_sensor: {}   # a laser scanner: keeps it off the walls, blind to the glass
  camera: {width: 320, height: 240, hfov: 60, mount_height: 0.35, pitch: 15, rate: 10}

goal: {position: [7.5, 0.0], radius: 0.3}
time_limit: 60
