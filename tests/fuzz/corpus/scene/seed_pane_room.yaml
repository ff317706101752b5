# A small room with one glass pane ahead of the robot and an opaque box beside it (render CLI tests).
materials:
  - {name: floor, color: [1, 1, 1], texture: {kind: carpet, scale: 0.5}}
  - {name: wall, color: [1, 1, 1], texture: {kind: brick, scale: 0.6}}
  - {name: box, color: [0.6, 0.35, 0.2]}
  - {name: glass, type: glass}
floor: {material: floor, size: [8, 6], center: [2, 0]}
room: {size: [8, 6], center: [2, 0], height: 2.5, material: wall}
objects:
  - {name: pane, shape: pane, width: 1.2, height: 1.5, pose: {xyz: [2, 0, 0.75]}, material: glass}
  - {name: box, shape: box, size: [0.4, 0.4, 0.4], pose: {xyz: [2.5, 1.0, 0.2]}, material: box}
lights:
  - {type: directional, direction: [0.3, 0.4, -1], intensity: 0.7}
  - {type: point, position: [1, 0.5, 2.3], intensity: 0.6}
robot:
  start: {x: 0, y: 0, yaw: 0}
  camera: {width: 160, height: 120, hfov: 60}
