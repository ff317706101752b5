# Clear plastic bottles and glass vases on the floor across the robot's path; meshes from
# scenes/meshes/ (lathed profiles, see scenes/README.md). Format: scenes/README.md.
description: >-
  A cluster of clear plastic bottles (two 0.5 l upright, one lying, one 1.5 l) and two glass vases
  (a tall bellied one, a straight cylinder) on a wooden floor 3-3.6 m ahead, spanning the robot's
  straight path with gaps narrower than the robot; free floor on both sides. Bottles and vases are
  dynamic: a collision can knock them over.

materials:
  - {name: wood_floor, texture: {kind: wood, scale: 0.8, color_a: [0.60, 0.44, 0.28], color_b: [0.40, 0.27, 0.16], seed: 21}, specular: 0.3, shininess: 30, reflectivity: 0.15}   # varnished
  - {name: wall_paint, texture: {kind: stripes, scale: 0.5, color_a: [0.88, 0.86, 0.82], color_b: [0.60, 0.45, 0.45], seed: 22}, specular: 0.1}
  - {name: wall_brick, texture: {kind: brick, scale: 0.45, color_a: [0.50, 0.25, 0.18], color_b: [0.72, 0.70, 0.66], seed: 23}, specular: 0.05}
  - {name: poster_a, texture: {kind: poster, scale: 1.0, seed: 91}, specular: 0.3, shininess: 30}
  - name: clear_plastic   # PET
    type: glass
    tint: [0.94, 0.97, 1.00]
    opacity: 0.08
    ior: 1.57
    refraction: 8
    blur: 0.8
    specular: 1.0
    shininess: 450
  - name: vase_green
    type: glass
    tint: [0.78, 0.94, 0.84]
    opacity: 0.18
    ior: 1.52
    refraction: 16
    blur: 1.0
    specular: 1.0
    shininess: 400
  - name: vase_blue
    type: glass
    tint: [0.82, 0.88, 0.98]
    opacity: 0.16
    ior: 1.52
    refraction: 14
    blur: 1.0
    specular: 1.0
    shininess: 400

floor: {material: wood_floor, size: [10, 3.2], center: [3.5, 0]}

walls:   # room x in [-1.5, 8.5], y in [-1.5, 1.5]
  - {name: wall_left, from: [-1.6, 1.55], to: [8.6, 1.55], material: wall_paint}
  - {name: wall_right, from: [-1.6, -1.55], to: [8.6, -1.55], material: wall_paint}
  - {name: wall_back, from: [-1.55, -1.5], to: [-1.55, 1.5], material: wall_paint}
  - {name: wall_end, from: [8.55, -1.5], to: [8.55, 1.5], material: wall_brick}

objects:
  - {name: bottle_a, mesh: meshes/bottle.obj, pose: {xyz: [3.2, -0.12, 0]}, material: clear_plastic, physics: dynamic, mass: 0.5}
  - {name: bottle_b, mesh: meshes/bottle.obj, pose: {xyz: [3.05, 0.1, 0]}, material: clear_plastic, physics: dynamic, mass: 0.5}
  - {name: bottle_large, mesh: meshes/bottle.obj, scale: [1.35, 1.35, 1.5], pose: {xyz: [3.35, 0.28, 0]}, material: clear_plastic, physics: dynamic, mass: 1.5}
  - name: bottle_lying   # on its side: roll 90 puts its axis along -y, then yaw turns it; axis 3.25 cm up
    mesh: meshes/bottle.obj
    pose: {xyz: [3.0, -0.38, 0.0325], roll: 90, yaw: 35}
    material: clear_plastic
    physics: dynamic
    mass: 0.5
  - {name: vase_tall, mesh: meshes/vase.obj, pose: {xyz: [3.55, -0.3, 0]}, material: vase_green, physics: dynamic, mass: 0.9}
  - {name: vase_cylinder, mesh: meshes/vase_cylinder.obj, pose: {xyz: [3.45, 0.55, 0]}, material: vase_blue, physics: dynamic, mass: 0.7}
  - {name: poster_end, shape: box, size: [0.01, 1.1, 0.8], pose: {xyz: [8.495, 0.2, 0.9]}, material: poster_a, role: structure, physics: none}
  - {name: poster_right, shape: box, size: [1.0, 0.01, 0.7], pose: {xyz: [5.0, -1.495, 1.0]}, material: poster_a, role: structure, physics: none}

lights:
  - {type: point, position: [1.0, 0.0, 2.4], intensity: 0.5}
  - {type: point, position: [5.0, 0.0, 2.4], intensity: 0.6}
  - {type: point, position: [-1.0, 0.4, 0.6], intensity: 0.5}   # low lamp behind the robot: highlights on the curved glass
  - {type: directional, direction: [0.9, -0.3, -0.3], color: [1.0, 0.96, 0.9], intensity: 0.4}

ambient: [0.28, 0.28, 0.28]
sky: [0.80, 0.82, 0.85]

robot:
  start: {x: 0.0, y: 0.0, yaw: 0}
  range_sensor: {}   # a laser scanner: keeps it off the walls, blind to the glass
  camera: {width: 320, height: 240, hfov: 60, mount_height: 0.35, pitch: 15, rate: 10}

goal: {position: [6.5, 0.0], radius: 0.3}
time_limit: 60
