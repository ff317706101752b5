# The soak's sweep (tests/soak/sweep_soak): 1000 grid samples x 2 detectors = 2000 short
# episodes (1.5 s at 32x24, ground truth or no camera), so the kills and resumes, not the
# episodes, take the time.
description: soak sweep, 50 pane offsets x 20 yaws x truth/none
scene: ../../scenes/corridor_pane.yaml
detectors: [truth, none]
controllers: [turn]
sampling: {method: grid, seed: 5}
episode: {max_time: 1.5, width: 32, height: 24}
parameters:
  - {name: pane_x, object: glass_pane, field: x, range: [-2.6, -1.0], steps: 50}
  - {name: pane_yaw, object: glass_pane, field: yaw_deg, range: [-30, 30], steps: 20}
