# Section 6.1: "fairly robust to ... displacement perpendicular to the insertion axis". DE-9,
# the start position error along x (the connector's long axis) and y (the edge search's
# direction) on a grid, 10 trials each; the rest of the start error is the world's default.
# The fast DE-9 skill (skills/dconnector_9pin_fast.yaml, issue 15) on the same grid and seeds
# as experiments/robustness_perpendicular.yaml's slow one: where it cannot seat it must say so (a
# failure), never declare the goal.
sweep: robustness_perpendicular_fast
skill: ../skills/dconnector_9pin_fast.yaml
world: ../worlds/dconnector_9pin_fast.yaml
trials: 10
seed: 20000
max_time: 30 s
parameters:
  start.position_error.x: {grid: [-3 mm, -2 mm, -1 mm, 0 mm, 1 mm, 2 mm, 3 mm]}
  start.position_error.y: {grid: [-2 mm, 0.4 mm, 2 mm]}
