# The DD-50 by the fast D-sub skill with sweeps/dsub_D_fast.yaml's shell numbers (set by hand on
# pilot seeds) and the speeds, goal dither and hold that `smp tune tunes/dsub_D_fast.yaml` found.
# These 1000 seeds (113000-113999) are new: no person or tool tuned on them.
sweep: dsub_D_fast_tuned
description: >
  Fast DD-50 insertion by the fast D-sub skill, with the start error drawn per trial: position
  error normal about the world's default with 0.5 mm (x, y) and 0.3 mm (z) standard deviation,
  rotation error normal about the default with 0.3 deg standard deviation about each axis.
skill: ../skills/dsub_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 1000
seed: 113000
max_time: 30 s
parameters:
  dsub.shell: D
  dsub.clearance: 0.2 mm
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
  grasp.slip_force: 400 N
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
