# Test split: doors, vases, cylinders and spills in a hall and a partitioned corridor, on brick
# and striped floors with brick, striped and poster walls: no layout, glass shape or texture kind
# of train.yaml appears here. Format: scenes/README.md, "Data-generation specs".
# Make it: glassbot datagen scenes/datagen/test.yaml --out /tmp/test --count 500 --seed 2 --jobs 2
description: >-
  Unseen test views: glass doors, vases, cylinders, water spills; hall and partition layouts;
  brick and striped floors, brick, striped and poster walls.

image: {width: 320, height: 240}

bases:
  - {scene: layouts/hall.yaml}
  - {scene: ../glass_door.yaml}   # its partition and door frame stay, the door and its handles go

floor:
  textures: [brick, stripes]
  variants: 6
  color_a: {min: [0.35, 0.3, 0.25], max: [0.8, 0.75, 0.7]}
  color_b: {min: [0.1, 0.1, 0.08], max: [0.45, 0.4, 0.35]}
  scale: [0.3, 1.0]
  specular: [0.05, 0.4]
  p_glossy: 0.35        # polished, waxed or wet floors mirror the scene (glass is not the only mirror)
  reflectivity: [0.15, 0.7]

walls:
  textures: [brick, stripes, poster]
  variants: 6
  color_a: {min: [0.4, 0.3, 0.25], max: [0.9, 0.85, 0.8]}
  color_b: {min: [0.2, 0.2, 0.2], max: [0.7, 0.7, 0.7]}
  scale: [0.3, 1.2]
  specular: [0.02, 0.2]

glass:
  p_none: 0.2
  p_empty_frame: 0.5          # half the negatives: an empty door frame where a door would stand
  count: [1, 2]
  shapes: {door: 2, vase: 2, cylinder: 2, spill: 1}
  distance: [0.5, 5.5]
  lateral: [-0.8, 0.8]
  yaw: [-35, 35]
  material:
    tint: {min: [0.8, 0.88, 0.85], max: [1.0, 1.0, 1.0]}
    opacity: [0.05, 0.22]
    ior: [1.33, 1.6]
    refraction: [4, 18]
    blur: [0.5, 3.0]
    specular: [0.6, 1.0]
    shininess: [150, 500]
    p_frosted: 0.1            # frosted or etched glass: scatters what lies behind it
    scatter: [2, 12]
    p_dirty: 0.5              # dust, streaks and fingerprints
    dust: [0.02, 0.4]
    fingerprints: [0.0, 0.8]
    p_marked: 0.25            # safety markings, bands or dots
    mark_height: [0.8, 1.6]
    mark_band: [0.02, 0.1]
  door: {width: [0.8, 1.0], height: [1.9, 2.2], frame: [0.03, 0.08]}
  fittings:                   # a door has its frame; bars and handles (scenes/README.md, "Fittings")
    material: {textures: none, variants: 12, color_a: {min: [0.04, 0.04, 0.045], max: [0.9, 0.9, 0.92], linked: true}, specular: [0.2, 0.8], shininess: [15, 120]}   # black to bare and white
    mullions: {p: 0.15, count: 1, face_width: [0.03, 0.08]}
    transoms: {p: 0.3, count: [1, 2], face_width: [0.03, 0.1]}
    handle: {p: 0.85, types: [pull_bar, knob, push_plate], height: [0.9, 1.1], offset: [-0.85, 0.85], length: [0.25, 0.8]}
  vase: {mesh: [../meshes/vase.obj, ../meshes/vase_cylinder.obj], scale: [0.8, 1.8], distance: [0.4, 2.2]}
  cylinder: {radius: [0.04, 0.2], height: [0.1, 0.6], distance: [0.4, 2.5]}
  spill: {mesh: ../meshes/puddle.obj, length: [0.4, 1.6], width: [0.3, 1.0], distance: [0.5, 3.0]}

distractors:
  count: [0, 3]
  shapes: [box, cylinder, sphere]
  size: [0.1, 0.6]
  distance: [0.6, 5.0]
  surface: {textures: [none, brick, stripes, poster], variants: 4}

lights:
  directional: [0, 2]
  point: [1, 3]
  intensity: [0.2, 0.7]
  ambient: [0.15, 0.35]

camera:
  height: [0.25, 0.6]
  pitch: [5, 25]
  hfov: [50, 75]
  path: [0.0, 0.6]
  lateral: [-0.3, 0.3]
  yaw: [-15, 15]

sensor:
  noise: [0.0, 3.0]
  blur: [0.0, 0.8]
  vignetting: [0.0, 0.3]
  p_jpeg: 0.2
  jpeg_quality: [60, 95]
