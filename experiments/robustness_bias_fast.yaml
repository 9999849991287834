# Section 6.1: "biasing the insertion axis direction by rotating slightly about the x-axis to
# 'open' the approaching connector improves the robustness significantly". DE-9: the commanded
# start rotation about x (the bias, known to the robot) against an unknown tilt about x (the
# error), 10 trials each; the rest of the start error is the world's default.
# The fast DE-9 skill (skills/dconnector_9pin_fast.yaml, issue 15) on the same grid and seeds
# as experiments/robustness_bias.yaml's slow one: where it cannot seat it must say so (a
# failure), never declare the goal.
sweep: robustness_bias_fast
skill: ../skills/dconnector_9pin_fast.yaml
world: ../worlds/dconnector_9pin_fast.yaml
trials: 10
seed: 40000
max_time: 30 s
parameters:
  start.rotation.x: {grid: [-3 deg, -1.5 deg, 0 deg, 1.5 deg, 3 deg]}
  start.rotation_error.x: {grid: [-2 deg, 0 deg, 2 deg]}
