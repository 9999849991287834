# The fast D-sub skill on the DC-37 where a real arm's cell differs from the cell it was tuned in
# (issue 35), on seeds 162000-162399 that nothing was tuned on: the shell's numbers and the draws of
# sweeps/dsub_C_fast_physics.yaml, as it draws them, and per trial what
# experiments/real_arm_dconnector_25pin_fast.yaml draws beyond them: a slower servo (2-20 ms) with a
# latency (0-8 ms), a fixture out of true (turned up to 1 deg, tilted 0.35 deg about each of x and
# y), the grasp's damping and slip force and torque 40 % either side of the world's (300 N, 1.5 N
# m), and each draw with the Lord-class sensor and with the UR e-Series' own (a grid: 200 trials
# each).
sweep: real_arm_dsub_C_fast
description: >
  Fast DC-37 insertion by the fast D-sub skill with the physics, a slow servo with a latency, a
  misaligned fixture, the grasp and the sensor drawn.
skill: ../skills/dsub_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 200
seed: 162000
max_time: 30 s
parameters:
  dsub.shell: C
  edge_arm: 27 mm             # the C shell's D is 54.8 mm wide (issue 35)
  # The DC-37's 37 contacts rub up to 122 N (the datasheet's 3.3 N a contact): the floor gate
  # above that and the walls' friction, the push's stall above the gate (15.3 mm/s at 0.0876
  # mm/s/N: 175 N), its guarded limit, and a grip and a force limit to take it.
  floor_force: 150 N
  seat_admittance: 0.0876 mm/s/N
  seat_max_force: 240 N
  supervisor.max_force: 350 N
  # Over the long mouth the pitch about y stays stiff (an end caught on the mouth tilted the
  # plug 3 deg and the push took it in so: 6 jams in 200 pilot trials with 0.1 rad/s/Nm, none
  # with 0), the yaw complies (a long shell leaves little yaw play, as sweeps/dsub_C.yaml), and
  # a turn of the tool by 2 deg in the shell is a jam to back out of (seated plugs turned it at
  # most 1.3 deg in 100 pilot trials; the 7 false goals had turned it 3.4 deg).
  tilt_y_admittance: 0 rad/s/Nm
  search_yaw: 1 rad/s/Nm
  jam_tilt: 2 deg
  # A retry began with the tool as much as 1.9 deg off where the search began (the slack of
  # upright), and a plug that seated then turned the tool 2 deg: 4 false jams in the first 1000
  # held-out trials (seeds 108000-108999). The search's tilt is bounded tighter.
  upright_slack: 0.5 deg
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
  servo.dead_time: {uniform: [0 ms, 8 ms]}
  receptacle.yaw: {uniform: [-1 deg, 1 deg]}
  receptacle.tilt_x: {uniform: [-0.35 deg, 0.35 deg]}
  receptacle.tilt_y: {uniform: [-0.35 deg, 0.35 deg]}
  grasp.linear_damping: {uniform: [6 N s/m, 14 N s/m]}
  grasp.angular_damping: {uniform: [0.03 N m s/rad, 0.07 N m s/rad]}
  grasp.slip_force: {uniform: [180 N, 420 N]}
  grasp.slip_torque: {uniform: [0.9 N m, 2.1 N m]}
  sensor.model: {grid: [lord_15_50, ur_eseries]}
