# The fast DB-25 skill (skills/dconnector_25pin_fast.yaml: the fast DE-9 skill's strategy with
# the slow DB-25 skill's tilt compliance, a firmer widened search and a bound on the tilt)
# polished by `smp tune` (docs/tuning.md, issue 15): its motion speeds, the edge's travel, the
# goal's x dither, the entry depth, the seat push and the goal hold, searched on 60 training
# trials whose cell physics is drawn per trial as in sweeps/dconnector_25pin_fast_physics.yaml
# (seeds 63000-63059), the best checked on 500 held-out trials of that distribution (seeds
# 77000-77499). The hand rewrite was piloted on seeds 93000-93159; no person or tool tuned on
# 76000-77499. Its held-out check found 4 false goals in 500: all four had gone through the
# widened search, whose firmer push was then taken out of the skill by hand (the searched values
# kept), so the skill's own held-out figures are on seeds 76000-76999 and 78000-78499
# (sweeps/dconnector_25pin_fast*.yaml). (tunes/dsub_B_fast.yaml is the tool's first proof run,
# on skills/dsub.yaml.)
tune: dconnector_25pin_fast
description: >
  The fast DB-25 skill's speeds, edge travel, goal dither, entry depth, seat push, seat travel and
  goal hold searched for the fastest median insertion, with the cell's physics drawn per trial,
  at least 98 % of the training trials seated and no false goal.
skill: ../skills/dconnector_25pin_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
search:
  lift_speed: {low: 3 mm/s, high: 15 mm/s, scale: log}         # up the shell's wall
  edge_stick_speed: {low: 15 mm/s, high: 60 mm/s, scale: log}  # over the wall to the centre
  connector_width: {low: 7.9 mm, high: 8.9 mm}   # less what the flange goes on after the event
  insert_speed: {low: 3 mm/s, high: 12 mm/s, scale: log}       # the push over the mouth
  entry_depth: {low: 1.2 mm, high: 2 mm}         # below the landing that means "went in"
  seat_speed: {low: 14.5 mm/s, high: 19 mm/s, scale: log}      # the push in the shell: it
                                                 # stalls at 116-152 N (0.125 mm/s/N)
  wiggle_frequency: {low: 2 Hz, high: 5 Hz, scale: log}        # the goal's x dither
  wiggle_rate: {low: 15 mm/s, high: 45 mm/s, scale: log}       # its peak speed
  goal_hold: {low: 0.05 s, high: 0.6 s}          # the correlation held below 0.95 (the floor
                                                 # gate, not the hold, says the plug is home)
training:
  trials: 60
  seed: 63000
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
held_out: {trials: 500, seed: 77000}
objective: median_time
constraint: {success: 0.98, false_goals: 0}
budget: {evaluations: 80, wall_time: 30 min}
optimizer: {algorithm: cmaes, population: 8, seed: 1, step: 0.15}
