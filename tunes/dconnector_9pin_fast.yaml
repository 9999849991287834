# The fast DE-9 skill (skills/dconnector_9pin_fast.yaml, rewritten by hand from the paper's
# skills/dconnector_9pin.yaml) polished by `smp tune` (docs/tuning.md, issue 15): its motion
# speeds, the edge's travel, the x dither, the seat travel and the goal hold, searched on 60
# training trials with the start error of sweeps/dconnector_9pin.yaml (seeds 61000-61059), the
# best checked on 1000 held-out trials (seeds 72000-72999). The hand rewrite was piloted on seeds
# 90000-90039; no person or tool tuned on 72000-72999 (the goal sweeps score on 10000-10499 and
# 20000-20499, the DB-25's tune on 60000-60039 and 70000-70199).
# The first search of this file (40 trials, goal_hold from 0.05 s, no seat_travel) reached a
# 0.053 s hold and a 2.06 s median, 40/40 on training; its held-out check (seeds 71000-71999)
# found 22 false goals in 1000: the goal came before the plug had reached the floor. Hence the
# hold's range from the hand value up, the seat travel searched, more training trials, and new
# held-out seeds (docs/results.md, "Fast skills").
tune: dconnector_9pin_fast
description: >
  The fast DE-9 skill's speeds, edge travel, x dither, seat travel and goal hold searched for the fastest
  median insertion with every training trial seated and no false goal.
skill: ../skills/dconnector_9pin_fast.yaml
world: ../worlds/dconnector_9pin.yaml
search:
  lift_speed: {low: 3 mm/s, high: 15 mm/s, scale: log}         # up the shell's wall
  edge_stick_speed: {low: 15 mm/s, high: 60 mm/s, scale: log}  # over the wall to the centre
  connector_width: {low: 7.9 mm, high: 8.9 mm}   # less what the flange goes on after the event
  insert_speed: {low: 3 mm/s, high: 12 mm/s, scale: log}       # the push over the mouth
  seat_speed: {low: 6 mm/s, high: 20 mm/s, scale: log}         # the push in the shell
  wiggle_frequency: {low: 1 Hz, high: 4 Hz, scale: log}        # the x dither (and its goal test)
  wiggle_rate: {low: 12 mm/s, high: 50 mm/s, scale: log}       # its peak speed
  seat_travel: {low: 3.6 mm, high: 4.6 mm}       # in the shell before the correlation starts
  goal_hold: {low: 0.2 s, high: 0.6 s}           # the correlation held below 0.95
training:
  trials: 60
  seed: 61000
  max_time: 30 s
  parameters:
    dsub.clearance: 0.2 mm
    start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
    start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
    start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
    start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
    start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
    start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
held_out: {trials: 1000, seed: 72000}
objective: median_time
constraint: {success: 0.99, false_goals: 0}
budget: {evaluations: 88, wall_time: 45 min}
optimizer: {algorithm: cmaes, population: 8, seed: 1, step: 0.15}
