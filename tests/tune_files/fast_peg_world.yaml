# The round peg's cell for the tuner's tests (tests/tune_files/fast_peg.yaml): a 10 mm peg
# 2 mm above a 10 mm deep hole, on its axis.
world: fast_peg
seed: 1
part:
  kind: round_peg
round_peg:
  diameter: 10 mm
  clearance: 0.05 mm
  depth: 10 mm
  hole_chamfer_width: 0.5 mm
  hole_chamfer_angle: 45 deg
start:
  position: [0, 0, 2 mm]
  position_error: [0, 0, 0]
  rotation_error: [0, 0, 0]
sensor:
  model: lord_15_50
grasp:
  kind: compliant
supervisor:
  max_force: 50 N
  max_torque: 4 N m
  frozen_samples: 8
