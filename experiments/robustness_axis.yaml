# Section 6.1: "quite sensitive to errors in the insertion axis". DE-9, the error of the
# insertion axis's direction: the plug tilted about x (across the connector) and about y
# (along it) on a grid, 10 trials each; the rest of the start error is the world's default.
sweep: robustness_axis
skill: ../skills/dconnector_9pin.yaml
world: ../worlds/dconnector_9pin.yaml
trials: 10
seed: 30000
max_time: 65 s
parameters:
  start.rotation_error.x: {grid: [-3 deg, -2 deg, -1 deg, 0 deg, 1 deg, 2 deg, 3 deg]}
  start.rotation_error.y: {grid: [0 deg, 2 deg]}
