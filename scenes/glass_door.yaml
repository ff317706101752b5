# A closed glass door in a partition wall (aluminium door frame and pull handles, no kick plate),
# with an open passage beside the wall. Format: scenes/README.md.
description: >-
  A partition wall crosses the corridor 4 m ahead. In it, straight ahead of the robot, a closed
  glass door 0.9 m wide and 2.1 m tall in a thin aluminium frame; the only way to the goal is the
  0.75 m opening between the partition's end and the left wall. Tiled floor, painted walls, posters
  beyond the door so the glass has texture behind it.

materials:
  - {name: floor_tiles, texture: {kind: tiles, scale: 0.5, color_a: [0.58, 0.56, 0.53], color_b: [0.30, 0.29, 0.28], seed: 12}, specular: 0.35, shininess: 40, reflectivity: 0.35}   # polished
  - {name: wall_paint, texture: {kind: stripes, scale: 0.6, color_a: [0.84, 0.85, 0.80], color_b: [0.45, 0.55, 0.50], seed: 13}, specular: 0.1}
  - {name: partition_paint, color: [0.80, 0.78, 0.72], specular: 0.15, shininess: 20}
  - {name: aluminium, color: [0.62, 0.63, 0.65], specular: 0.6, shininess: 60}
  - {name: poster_a, texture: {kind: poster, scale: 1.0, seed: 71}, specular: 0.3, shininess: 30}
  - {name: poster_b, texture: {kind: poster, scale: 0.9, seed: 83}, specular: 0.3, shininess: 30}
  - name: door_glass
    type: glass
    tint: [0.88, 0.96, 0.94]
    opacity: 0.14
    ior: 1.52
    refraction: 10
    blur: 1.5
    specular: 1.0
    shininess: 400
    manifestation: {kind: dots, heights: [1.0, 1.5], band: 0.05, pitch: 0.08}   # the safety dots of glass doors
    dirt: {dust: 0.05, fingerprints: 0.6, seed: 12}   # handled: smudges at hand height

floor: {material: floor_tiles, size: [12, 3.2], center: [4.25, 0]}

walls:   # corridor y in [-1.5, 1.5]; partition at x = 4 from the right wall to y = 0.75
  - {name: wall_left, from: [-1.6, 1.55], to: [10.1, 1.55], material: wall_paint}
  - {name: wall_right, from: [-1.6, -1.55], to: [10.1, -1.55], material: wall_paint}
  - {name: wall_back, from: [-1.55, -1.5], to: [-1.55, 1.5], material: wall_paint}
  - {name: wall_end, from: [10.05, -1.5], to: [10.05, 1.5], material: wall_paint}
  - {name: partition_right, from: [4.0, -1.5], to: [4.0, -0.71], material: partition_paint}
  - {name: partition_left, from: [4.0, 0.31], to: [4.0, 0.75], material: partition_paint}
  - {name: partition_lintel, from: [4.0, -0.71], to: [4.0, 0.31], bottom: 2.16, material: partition_paint}

objects:
  - name: glass_door
    shape: pane
    width: 0.9
    height: 2.09
    thickness: 0.01
    pose: {xyz: [4.0, -0.2, 1.055]}   # y in [-0.65, 0.25], 1 cm above the floor
    material: door_glass
    # the door frame fills the partition's opening: jambs y in [-0.71, -0.65] and [0.25, 0.31]
    # from the floor, the head z in [2.10, 2.16] under the lintel
    frame: {face_width: 0.06, depth: 0.12, sides: [head, jambs], to_floor: true, material: aluminium}
    # pull bars back to back, 0.1 m in from the left edge, z in [0.85, 1.2]: above the camera's
    # usual view
    handle: {type: pull_bar, height: 1.025, offset: 0.35, length: 0.35, width: 0.024, projection: 0.032, material: aluminium}
  - {name: poster_beyond_a, shape: box, size: [0.01, 1.1, 0.8], pose: {xyz: [9.995, -0.4, 1.0]}, material: poster_a, role: structure, physics: none}
  - {name: poster_beyond_b, shape: box, size: [0.9, 0.01, 0.7], pose: {xyz: [6.5, -1.495, 1.1]}, material: poster_b, role: structure, physics: none}
  - {name: poster_near, shape: box, size: [0.9, 0.01, 0.7], pose: {xyz: [1.8, 1.495, 1.2]}, material: poster_a, role: structure, physics: none}

lights:
  - {type: point, position: [1.0, 0.0, 2.4], intensity: 0.5}
  - {type: point, position: [7.0, 0.0, 2.4], intensity: 0.6}   # beyond the door: lights what is seen through it
  - {type: point, position: [-1.2, -0.3, 1.0], intensity: 0.4}  # behind the robot: mirror highlight on the door
  - {type: directional, direction: [0.3, -0.4, -1.0], color: [1.0, 0.97, 0.92], intensity: 0.35}  # overhead fill

ambient: [0.28, 0.28, 0.28]
sky: [0.80, 0.82, 0.85]

robot:
  start: {x: 0.0, y: 0.0, yaw: 0}
  range_sensor: {}   # a laser scanner: keeps it off the walls, blind to the glass
  camera: {width: 320, height: 240, hfov: 60, mount_height: 0.35, pitch: 15, rate: 10}

goal: {position: [7.5, 0.0], radius: 0.3}
time_limit: 60
