# Data-generation layout (test only): a wide 9 x 7 m hall with two free-standing partition walls,
# a shape no training layout has. Retextured and furnished by `glassbot datagen`
# (scenes/README.md, "Data-generation specs").
description: Hall 9 x 7 m with two partitions; test layout for datagen.

materials:
  - {name: floor_placeholder, color: [0.5, 0.5, 0.5]}
  - {name: wall_placeholder, color: [0.8, 0.8, 0.8]}

floor: {material: floor_placeholder, size: [9.2, 7.2], center: [3.0, 0.0]}
room: {size: [9.0, 7.0], center: [3.0, 0.0], material: wall_placeholder}
walls:
  - {name: partition_a, from: [2.5, 1.2], to: [2.5, 3.5], height: 2.0, material: wall_placeholder}
  - {name: partition_b, from: [5.0, -3.5], to: [5.0, -1.0], height: 1.6, material: wall_placeholder}

robot:
  start: {x: -1.0, y: 0.0, yaw: 0}
goal: {position: [6.8, 0.4], radius: 0.3}
