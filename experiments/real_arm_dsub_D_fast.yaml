# The fast D-sub skill on the DD-50 where a real arm's cell differs from the cell it was tuned in
# (issue 35), on seeds 163000-163399 that nothing was tuned on: the shell's numbers and the draws of
# sweeps/dsub_D_fast_tuned_physics.yaml, as it draws them, and per trial what
# experiments/real_arm_dconnector_25pin_fast.yaml draws beyond them: a slower servo (2-20 ms) with a
# latency (0-8 ms), a fixture out of true (turned up to 1 deg, tilted 0.35 deg about each of x and
# y), the grasp's damping and slip force and torque 40 % either side of the world's (400 N, 1.5 N
# m), and each draw with the Lord-class sensor and with the UR e-Series' own (a grid: 200 trials
# each).
sweep: real_arm_dsub_D_fast
description: >
  Fast DD-50 insertion by the fast D-sub skill with the physics, a slow servo with a latency, a
  misaligned fixture, the grasp and the sensor drawn.
skill: ../skills/dsub_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 200
seed: 163000
max_time: 30 s
parameters:
  dsub.shell: D
  # The taller shell (as sweeps/dsub_D.yaml): the edge search's travel after contact lost is
  # 2.7 mm longer to reach the mouth's centre, and the plug starts 2 mm further out.
  connector_width: 11.4 mm    # from where the face lies flat (issue 35; 11.114 mm before)
  edge_arm: 26 mm             # the D shell's D is 52.2 mm wide
  start.position.y: -14 mm
  # The DD-50's 50 contacts rub up to 165 N (the datasheet's 3.3 N a contact): the floor gate
  # above that and the walls' friction, the push's stall above the gate (15.3 mm/s at 0.0667
  # mm/s/N: 230 N), its guarded limit and reach (a 10 kN/m grasp gives 20 mm at 195 N: 15 of 200
  # pilot trials stopped short of the gate at the default 20 mm), and a grip and a force limit to
  # take it.
  floor_force: 195 N
  seat_admittance: 0.0667 mm/s/N
  seat_max_force: 300 N
  seat_reach: 35 mm
  supervisor.max_force: 450 N
  # As the DC-37's (sweeps/dsub_C_fast.yaml): the pitch about y stiff over the long mouth, the
  # yaw compliant, the search's tilt bounded to 0.5 deg, a 2 deg turn in the shell a jam to back
  # out of; and the push must go 2.5 mm below where it landed before the plug counts as in (at
  # 1.5 mm an end of the plug dipped into the mouth 2.7 mm off in x passed for in, and the seat
  # push jammed it: 2 of 400 DC-37 pilot trials, none at 2.5 mm).
  tilt_y_admittance: 0 rad/s/Nm
  search_yaw: 1 rad/s/Nm
  jam_tilt: 2 deg
  upright_slack: 0.5 deg
  entry_depth: 2.5 mm
  part.friction: {uniform: [0.15, 0.5]}
  dsub.clearance: {uniform: [0.1 mm, 0.3 mm]}
  part.mass: {uniform: [15 g, 100 g]}
  grasp.linear_stiffness: {uniform: [10000 N/m, 40000 N/m]}
  grasp.angular_stiffness: {uniform: [10 N m/rad, 40 N m/rad]}
  dsub.pin_force_per_contact: {uniform: [0.25 N, 3.3 N]}
  # Polished by `smp tune tunes/dsub_D_fast.yaml -j 2` (trained on seeds 66000-66059 with the
  # physics drawn; its own held-out check: 498/500, median 3.42 s, seeds 112000-112499). The push
  # in the shell at 17.5 mm/s stalls at 262 N.
  lift_speed: 7.713 mm/s
  edge_stick_speed: 57.69 mm/s
  insert_speed: 12 mm/s
  seat_speed: 17.5 mm/s
  search_time: 3.418 s
  wiggle_frequency: 3.454 Hz
  wiggle_rate: 18.6 mm/s
  goal_hold: 0.08263 s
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
  grasp.slip_force: {uniform: [240 N, 560 N]}
  grasp.slip_torque: {uniform: [0.9 N m, 2.1 N m]}
  sensor.model: {grid: [lord_15_50, ur_eseries]}
