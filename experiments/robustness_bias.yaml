# Section 6.1: "biasing the insertion axis direction by rotating slightly about the x-axis to
# 'open' the approaching connector improves the robustness significantly". DE-9: the commanded
# start rotation about x (the bias, known to the robot) against an unknown tilt about x (the
# error), 10 trials each; the rest of the start error is the world's default.
sweep: robustness_bias
skill: ../skills/dconnector_9pin.yaml
world: ../worlds/dconnector_9pin.yaml
trials: 10
seed: 40000
max_time: 65 s
parameters:
  start.rotation.x: {grid: [-3 deg, -1.5 deg, 0 deg, 1.5 deg, 3 deg]}
  start.rotation_error.x: {grid: [-2 deg, 0 deg, 2 deg]}
