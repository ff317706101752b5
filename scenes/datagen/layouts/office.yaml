# Data-generation layout (training): a 6 x 5 m office with a square pillar. Only the structure
# matters: `glassbot datagen` retextures the floor and walls and places glass, distractors and
# lights itself (scenes/README.md, "Data-generation specs").
description: Office room 6 x 5 m, one pillar off the robot's path; layout for datagen.

materials:
  - {name: floor_placeholder, color: [0.5, 0.5, 0.5]}
  - {name: wall_placeholder, color: [0.8, 0.8, 0.8]}

floor: {material: floor_placeholder, size: [6.2, 5.2], center: [2.0, 0.0]}
room: {size: [6.0, 5.0], center: [2.0, 0.0], material: wall_placeholder}
objects:
  - {name: pillar, shape: box, size: [0.4, 0.4, 2.5], pose: {xyz: [3.2, 1.6, 1.25]}, material: wall_placeholder, role: structure}

robot:
  start: {x: -0.6, y: -0.8, yaw: 0}
goal: {position: [4.6, 0.8], radius: 0.3}
