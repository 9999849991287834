# Section 6.1: "quite sensitive to errors in the insertion axis". DE-9, the error of the
# insertion axis's direction: the plug tilted about x (across the connector) and about y
# (along it) on a grid, 10 trials each; the rest of the start error is the world's default.
# The fast DE-9 skill (skills/dconnector_9pin_fast.yaml, issue 15) on the same grid and seeds
# as experiments/robustness_axis.yaml's slow one: where it cannot seat it must say so (a
# failure), never declare the goal.
sweep: robustness_axis_fast
skill: ../skills/dconnector_9pin_fast.yaml
world: ../worlds/dconnector_9pin_fast.yaml
trials: 10
seed: 30000
max_time: 30 s
parameters:
  start.rotation_error.x: {grid: [-3 deg, -2 deg, -1 deg, 0 deg, 1 deg, 2 deg, 3 deg]}
  start.rotation_error.y: {grid: [0 deg, 2 deg]}
