# Training split for the detector: panes, glass boxes and bottles in corridors and an office, on
# tiled, wooden and carpeted floors. The test split (test.yaml) uses none of these layouts, glass
# shapes or texture kinds. Format: scenes/README.md, "Data-generation specs".
# Make it: glassbot datagen scenes/datagen/train.yaml --out /tmp/train --count 2000 --seed 1 --jobs 2
description: >-
  Training views: panes, glass boxes, bottles; corridor, bottle-room and office layouts; tiles,
  wood and carpet floors, painted (plain), wood and tiled walls.

image: {width: 320, height: 240}

bases:
  - {scene: ../corridor_pane.yaml}
  - {scene: ../bottles.yaml}
  - {scene: layouts/office.yaml}

floor:
  textures: [tiles, wood, carpet]
  variants: 6
  color_a: {min: [0.35, 0.3, 0.25], max: [0.8, 0.75, 0.7]}
  color_b: {min: [0.1, 0.1, 0.08], max: [0.4, 0.35, 0.3]}
  scale: [0.3, 1.0]
  tint: {min: [0.8, 0.8, 0.8], max: [1.0, 1.0, 1.0]}
  specular: [0.05, 0.4]
  p_glossy: 0.35        # polished, waxed or wet floors mirror the scene (glass is not the only mirror)
  reflectivity: [0.15, 0.7]

walls:
  textures: [none, wood, tiles]
  variants: 6
  color_a: {min: [0.5, 0.5, 0.45], max: [0.92, 0.9, 0.88]}
  color_b: {min: [0.2, 0.2, 0.2], max: [0.6, 0.6, 0.6]}
  scale: [0.3, 1.2]
  specular: [0.02, 0.2]

glass:
  p_none: 0.2                 # one view in five has no glass (negatives)
  p_empty_frame: 0.5          # half of them an empty pane frame: it looks like glass, is none
  count: [1, 2]
  shapes: {pane: 3, box: 1, bottle: 2}
  distance: [0.4, 3.5]        # the glass a robot is about to meet (3.5 m: beyond what it acts on)
  lateral: [-0.8, 0.8]
  yaw: [-35, 35]
  material:
    tint: {min: [0.82, 0.9, 0.88], max: [1.0, 1.0, 1.0]}
    opacity: [0.05, 0.22]
    ior: [1.45, 1.6]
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
  pane: {width: [0.6, 2.0], height: [0.6, 2.2], thickness: [0.006, 0.015], lift: [0.0, 0.4]}
  fittings:                   # what holds a pane (scenes/README.md, "Fittings"); none is likely too
    material: {textures: none, variants: 12, color_a: {min: [0.04, 0.04, 0.045], max: [0.9, 0.9, 0.92], linked: true}, specular: [0.2, 0.8], shininess: [15, 120]}   # black to bare and white
    frame: {p: 0.45, p_sill: 0.5, face_width: [0.03, 0.09], depth: [0.05, 0.12]}
    mullions: {p: 0.12, count: [1, 2], face_width: [0.02, 0.06]}
    transoms: {p: 0.12, count: [1, 2], face_width: [0.02, 0.06]}
    floor_channel: {p: 0.3, height: [0.03, 0.1], depth: [0.03, 0.06]}
    clamps: {p: 0.3, p_top: 0.25, count: [2, 3], length: [0.04, 0.15], depth: [0.03, 0.35], height: [0.03, 0.08], inset: [0.05, 0.25]}
    handle: {p: 0.1, types: [pull_bar, knob, push_plate], height: [0.85, 1.15], offset: [-0.8, 0.8], length: [0.2, 0.6]}
  box: {x: [0.2, 0.8], y: [0.2, 0.8], z: [0.2, 0.9]}
  bottle: {mesh: ../meshes/bottle.obj, scale: [0.8, 1.8], lying: 0.25, distance: [0.4, 2.0]}  # small: nearer

distractors:
  count: [0, 3]
  shapes: [box, cylinder, sphere]
  size: [0.1, 0.6]
  distance: [0.6, 5.0]
  surface: {textures: [none, wood, tiles], variants: 4}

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
