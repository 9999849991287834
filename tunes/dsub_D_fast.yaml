# The fast D-sub skill on the DD-50 (skills/dsub_fast.yaml with sweeps/dsub_D_fast.yaml's shell
# numbers, held fixed below) polished by `smp tune` (docs/tuning.md, issue 15): the motion speeds,
# the goal's x dither, the light search's time and the goal hold, searched on 60 training trials
# whose cell physics is drawn per trial as in sweeps/dsub_D_fast_physics.yaml (seeds
# 66000-66059), the best checked on 500 held-out trials of that distribution (seeds
# 112000-112499). The shell's numbers were found by hand on pilot seeds 103300-103899; no person
# or tool tuned on 110000-110999 or 35900-36399 (the hand-set skill's held-out runs), nor on
# 113000-113999 and 36400-36899 (the tuned skill's: sweeps/dsub_D_fast_tuned*.yaml).
tune: dsub_D_fast
description: >
  The fast D-sub skill's speeds, goal dither, light search time and goal hold on the DD-50,
  searched for the fastest median insertion, with the cell's physics drawn per trial, at least
  98 % of the training trials seated and no false goal.
skill: ../skills/dsub_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
search:
  lift_speed: {low: 3 mm/s, high: 15 mm/s, scale: log}         # up the shell's wall
  edge_stick_speed: {low: 15 mm/s, high: 60 mm/s, scale: log}  # over the wall to the centre
  insert_speed: {low: 3 mm/s, high: 12 mm/s, scale: log}       # the push over the mouth
  seat_speed: {low: 14.5 mm/s, high: 19 mm/s, scale: log}      # the push in the shell: it
                                                 # stalls at 217-285 N (0.0667 mm/s/N)
  search_time: {low: 1.5 s, high: 5 s}           # the light search before it widens
  wiggle_frequency: {low: 2 Hz, high: 5 Hz, scale: log}        # the goal's x dither
  wiggle_rate: {low: 15 mm/s, high: 45 mm/s, scale: log}       # its peak speed
  goal_hold: {low: 0.05 s, high: 0.6 s}          # the correlation held below 0.95
training:
  trials: 60
  seed: 66000
  max_time: 30 s
  parameters:
    dsub.shell: D
    connector_width: 11.4 mm    # from where the face lies flat (issue 35; 11.114 mm before)
    edge_arm: 26 mm             # the D shell's D is 52.2 mm wide
    start.position.y: -14 mm
    floor_force: 195 N
    seat_admittance: 0.0667 mm/s/N
    seat_max_force: 300 N
    seat_reach: 35 mm
    grasp.slip_force: 400 N
    supervisor.max_force: 450 N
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
    start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
    start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
    start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
    start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
    start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
    start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
held_out: {trials: 500, seed: 112000}
objective: median_time
constraint: {success: 0.98, false_goals: 0}
budget: {evaluations: 48, wall_time: 25 min}
optimizer: {algorithm: cmaes, population: 8, seed: 1, step: 0.25}
