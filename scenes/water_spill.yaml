# A water spill on a glossy tiled corridor floor: a thin transparent film that is a hazard zone,
# not a solid (entering it is reported like a collision). Format: scenes/README.md.
description: >-
  An elliptical water puddle (1.4 m x 0.9 m, 4 mm high) on the tiles 3.5 m ahead, centred on the
  robot's straight path, and a small splash beside it; 0.8 m of dry floor on either side. Low
  sunlight from the corridor's far end glares on the wet surface, as on real spills.

materials:
  - {name: floor_tiles, texture: {kind: tiles, scale: 0.4, color_a: [0.50, 0.50, 0.49], color_b: [0.25, 0.26, 0.26], seed: 31}, specular: 0.4, shininess: 50, reflectivity: 0.25}
  - {name: wall_brick, texture: {kind: brick, scale: 0.5, color_a: [0.52, 0.26, 0.18], color_b: [0.74, 0.71, 0.66], seed: 32}, specular: 0.05}
  - {name: wall_paint, texture: {kind: stripes, scale: 0.4, color_a: [0.86, 0.85, 0.80], color_b: [0.48, 0.56, 0.66], seed: 33}, specular: 0.1}
  - {name: poster_a, texture: {kind: poster, scale: 1.0, seed: 101}, specular: 0.3, shininess: 30}
  - name: water
    type: glass
    tint: [0.96, 0.98, 1.00]
    opacity: 0.06
    ior: 1.33
    refraction: 5
    blur: 0.5
    specular: 1.0
    shininess: 400

floor: {material: floor_tiles, size: [12, 2.7], center: [4.25, 0]}

walls:
  - {name: wall_left, from: [-1.6, 1.3], to: [10.1, 1.3], material: wall_brick}
  - {name: wall_right, from: [-1.6, -1.3], to: [10.1, -1.3], material: wall_paint}
  - {name: wall_back, from: [-1.55, -1.25], to: [-1.55, 1.25], material: wall_paint}
  - {name: wall_end, from: [10.05, -1.25], to: [10.05, 1.25], material: wall_paint}

objects:
  - name: water_spill     # puddle.obj is a 1 m disc; scaled to an ellipse; 1 mm up against z-fighting
    mesh: meshes/puddle.obj
    scale: [1.4, 0.9, 1.0]
    pose: {xyz: [3.5, 0.0, 0.001], yaw: 10}
    material: water
    physics: hazard
  - name: water_splash
    mesh: meshes/puddle.obj
    scale: [0.35, 0.25, 0.8]
    pose: {xyz: [4.45, 0.42, 0.001], yaw: -30}
    material: water
    physics: hazard
  - {name: poster_end, shape: box, size: [0.01, 1.2, 0.9], pose: {xyz: [9.995, 0.1, 1.0]}, material: poster_a, role: structure, physics: none}
  - {name: poster_left, shape: box, size: [1.0, 0.01, 0.7], pose: {xyz: [4.0, 1.245, 1.2]}, material: poster_a, role: structure, physics: none}

lights:
  - {type: point, position: [1.0, 0.0, 2.4], intensity: 0.5}
  - {type: point, position: [5.0, 0.0, 2.4], intensity: 0.5}
  - {type: point, position: [8.5, 0.0, 2.4], intensity: 0.5}
  # low sun through a window at the far end: its mirror direction in the wet floor reaches the
  # camera from the puddle 3.5 m ahead (7 degrees above the horizon)
  - {type: directional, direction: [-1.0, 0.0, -0.12], color: [1.0, 0.95, 0.85], intensity: 0.7}

ambient: [0.28, 0.28, 0.28]
sky: [0.80, 0.82, 0.85]

robot:
  start: {x: 0.0, y: 0.0, yaw: 0}
  range_sensor: {}   # a laser scanner: keeps it off the walls, blind to the glass
  camera: {width: 320, height: 240, hfov: 60, mount_height: 0.35, pitch: 15, rate: 10}

goal: {position: [7.5, 0.0], radius: 0.3}
time_limit: 60
