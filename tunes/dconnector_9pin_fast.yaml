# The fast DE-9 skill (skills/dconnector_9pin_fast.yaml, rewritten by hand from the paper's
# skills/dconnector_9pin.yaml) polished by `smp tune` (docs/tuning.md, issue 15): its motion
# speeds, the edge's travel, the goal's x dither, the entry depth, the seat push and the goal
# hold, searched on 60 training trials whose cell physics is drawn per trial as in
# sweeps/dconnector_9pin_fast_physics.yaml (seeds 62000-62059), the best checked on 500
# held-out trials of that distribution (seeds 75000-75499). The hand rewrite was piloted on
# seeds 90000-90039 and 91000-92799; no person or tool tuned on 74000-75499.
# History (docs/results.md, "Fast skills"):
# - The first search (40 trials, goal_hold from 0.05 s, no seat travel) reached a 0.053 s hold,
#   and its held-out check (seeds 71000-71999) found 22 false goals in 1000: the correlation,
#   low once the shell holds x, called the goal before the plug was on the floor.
# - The second (the hold from 0.2 s, a seat travel before the correlation, the default cell's
#   physics, seeds 61000-61059) held out 992/1000 (seeds 72000-72999), its x dither narrowed to
#   1.24 mm, and where the cell's physics differs seated 148/500 with 338 false goals: its 16 N
#   seat push stalled in the pins, and the seat travel, counted by the tool, was taken by the
#   grasp's give. Hence this one: a push past the datasheet's 30 N in a firmer grip
#   (worlds/dconnector_9pin_fast.yaml), the correlation started by the push's force rather than
#   its travel (so the hold may be short again), the search wiggle kept at the x start error's
#   3 sigma, and training on the varied physics.
tune: dconnector_9pin_fast
description: >
  The fast DE-9 skill's speeds, edge travel, goal dither, entry depth, seat push, seat travel and
  goal hold searched for the fastest median insertion, with the cell's physics drawn per trial,
  at least 98 % of the training trials seated and no false goal.
skill: ../skills/dconnector_9pin_fast.yaml
world: ../worlds/dconnector_9pin_fast.yaml
search:
  lift_speed: {low: 3 mm/s, high: 15 mm/s, scale: log}         # up the shell's wall
  edge_stick_speed: {low: 15 mm/s, high: 60 mm/s, scale: log}  # over the wall to the centre
  connector_width: {low: 7.9 mm, high: 8.9 mm}   # less what the flange goes on after the event
  insert_speed: {low: 3 mm/s, high: 12 mm/s, scale: log}       # the push over the mouth
  entry_depth: {low: 0.8 mm, high: 1.5 mm}       # below the landing that means "went in"
  seat_speed: {low: 16 mm/s, high: 22 mm/s, scale: log}        # the push in the shell: it
                                                 # stalls at 59-81 N (0.27 mm/s/N)
  wiggle_frequency: {low: 2 Hz, high: 5 Hz, scale: log}        # the goal's x dither
  wiggle_rate: {low: 15 mm/s, high: 45 mm/s, scale: log}       # its peak speed
  goal_hold: {low: 0.05 s, high: 0.6 s}          # the correlation held below 0.95 (the floor
                                                 # gate, not the hold, says the plug is home)
training:
  trials: 60
  seed: 62000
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
held_out: {trials: 500, seed: 75000}
objective: median_time
constraint: {success: 0.98, false_goals: 0}
budget: {evaluations: 80, wall_time: 30 min}
optimizer: {algorithm: cmaes, population: 8, seed: 1, step: 0.15}
