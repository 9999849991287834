# The DB-25 (shell B) skill made fast by `smp tune` (docs/tuning.md, issue 15): the motion speeds
# of skills/dsub.yaml and its goal hold, searched on 40 training trials with the start error of
# sweeps/dsub_B.yaml (seeds 60000-60039), the best one checked on 200 held-out trials (seeds
# 70000-70199). Neither set is a seed range a person or tool tuned on before (the hand tuning
# used 10000-10499 and 90000-90099, the goal sweeps score on 20000-20499). A quick check of the
# file: smp tune tunes/dsub_B_fast.yaml -j 2 --trials 4 --evaluations 6
tune: dsub_B_fast
description: >
  The DB-25 skill's speeds and goal hold searched for the fastest median insertion with at least
  99 % of the training trials seated and no false goal.
skill: ../skills/dsub.yaml
world: ../worlds/dsub.yaml
search:
  approach_speed: {low: 2 mm/s, high: 40 mm/s, scale: log}  # the edge search along y
  lift_speed: {low: 0.5 mm/s, high: 10 mm/s, scale: log}    # up the shell's wall: 8.9 mm of it
  insert_speed: {low: 1 mm/s, high: 8 mm/s, scale: log}     # the push while dithering
  goal_hold: {low: 0.5 s, high: 3 s}                        # the correlation held below 0.95
training:
  trials: 40
  seed: 60000
  max_time: 30 s
  parameters:
    dsub.shell: B
    dsub.clearance: 0.2 mm
    start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
    start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
    start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
    start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
    start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
    start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
held_out: {trials: 200, seed: 70000}
objective: median_time
constraint: {success: 0.99, false_goals: 0}
budget: {evaluations: 200, wall_time: 120 min}
# step 0.15: in a first check with 0.3 (4 trials, 9 evaluations) every candidate of the first
# generation failed the constraint (0 to 2 of 4 seated, up to 4 false goals): the skill's own
# values sit in a narrow feasible region, and the search should polish them, not jump away.
optimizer: {algorithm: cmaes, population: 8, seed: 1, step: 0.15}
