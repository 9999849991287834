# The fast round peg (skills/peg_in_hole_fast.yaml) where a real arm's cell differs from the cell it
# was tuned in (issue 35), on seeds 174000-174199 that nothing was tuned on: what
# experiments/physics_peg_in_hole_fast.yaml draws, as it draws it, and per trial a slower servo
# (2-20 ms) with a latency (0-8 ms), a fixture out of true (turned up to 1 deg, tilted 0.35 deg
# about each of x and y), the grasp's damping and slip force and torque 40 % either side of the
# world's (30 N, 0.6 N m), and each draw with the Lord-class sensor and with the UR e-Series' own (a
# grid: 100 trials each).
# Seeds 152000-152199 (the first run, of the skill before issue 35's goal from the landing) and
# 172000-172199 (the pilots of the change) were read to change the skill, so they are training.
sweep: real_arm_peg_in_hole_fast
description: >
  Round peg in hole, fast, with the physics, a slow servo with a latency, a misaligned fixture,
  the grasp and the sensor drawn.
skill: ../skills/peg_in_hole_fast.yaml
world: ../worlds/peg_in_hole.yaml
trials: 100
seed: 174000
max_time: 40 s
parameters:
  start.position_error.x: {uniform: [-2 mm, 2 mm]}
  start.position_error.y: {uniform: [-2 mm, 2 mm]}
  start.rotation_error.x: {uniform: [-1 deg, 1 deg]}
  start.rotation_error.y: {uniform: [-1 deg, 1 deg]}
  part.friction: {uniform: [0.15, 0.5]}
  round_peg.clearance: {uniform: [0.03 mm, 0.08 mm]}
  grasp.linear_stiffness: {uniform: [10 N/mm, 40 N/mm]}
  part.mass: {uniform: [20 g, 60 g]}
  servo.weld_timeconst: {uniform: [2 ms, 20 ms]}
  servo.dead_time: {uniform: [0 ms, 8 ms]}
  receptacle.yaw: {uniform: [-1 deg, 1 deg]}
  receptacle.tilt_x: {uniform: [-0.35 deg, 0.35 deg]}
  receptacle.tilt_y: {uniform: [-0.35 deg, 0.35 deg]}
  grasp.linear_damping: {uniform: [6 N s/m, 14 N s/m]}
  grasp.angular_damping: {uniform: [0.03 N m s/rad, 0.07 N m s/rad]}
  grasp.slip_force: {uniform: [18 N, 42 N]}
  grasp.slip_torque: {uniform: [0.36 N m, 0.84 N m]}
  sensor.model: {grid: [lord_15_50, ur_eseries]}
