# The fast DE-9 where a real arm's cell differs from the cell it was tuned in (issue 35), on seeds
# 160000-160399 that nothing was tuned on: everything sweeps/dconnector_9pin_fast_physics.yaml
# draws, as it draws it, and per trial a slower servo (the weld's time constant 2-20 ms against the
# default 4 ms, and a latency of 0-8 ms before the servo sees a command), a fixture out of true
# (turned up to 1 deg, tilted up to 0.5 deg: 0.35 deg about each of task x and y), and the grasp's
# damping and slip force and torque off the world's by up to 40 %; each draw with the Lord-class
# sensor and with the UR e-Series' own (a grid: 200 trials each). `smp sweep` reports what broke the
# skill (the sensitivity table, docs/sweeps.md). Seeds 140000-140199 (the first runs, without the
# latency and the e-Series sensor), 144000-144399 (pilots) and 146000-146399 (a held-out run of the
# skill before align_arm) are training trials now: their failures were read to change the skill
# (docs/results.md, "Where a real arm differs").
sweep: real_arm_dconnector_9pin_fast
description: >
  Fast DE-9 insertion with the physics, a slow servo with a latency, a misaligned fixture,
  the grasp and the sensor drawn.
skill: ../skills/dconnector_9pin_fast.yaml
world: ../worlds/dconnector_9pin_fast.yaml
trials: 200
seed: 160000
max_time: 30 s
parameters:
  part.friction: {uniform: [0.15, 0.5]}
  dsub.clearance: {uniform: [0.1 mm, 0.3 mm]}
  part.mass: {uniform: [15 g, 100 g]}
  grasp.linear_stiffness: {uniform: [10000 N/m, 40000 N/m]}
  grasp.angular_stiffness: {uniform: [10 N m/rad, 40 N m/rad]}
  dsub.pin_force_per_contact: {uniform: [0.25 N, 3.3 N]}
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
  servo.weld_timeconst: {uniform: [2 ms, 20 ms]}
  receptacle.yaw: {uniform: [-1 deg, 1 deg]}
  receptacle.tilt_x: {uniform: [-0.35 deg, 0.35 deg]}
  receptacle.tilt_y: {uniform: [-0.35 deg, 0.35 deg]}
  grasp.linear_damping: {uniform: [6 N s/m, 14 N s/m]}
  grasp.angular_damping: {uniform: [0.03 N m s/rad, 0.07 N m s/rad]}
  grasp.slip_force: {uniform: [72 N, 168 N]}
  grasp.slip_torque: {uniform: [0.6 N m, 1.4 N m]}
  servo.dead_time: {uniform: [0 ms, 8 ms]}
  sensor.model: {grid: [lord_15_50, ur_eseries]}
