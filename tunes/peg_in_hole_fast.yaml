# The round peg skill (skills/peg_in_hole.yaml, with the square peg's two hand changes of session
# 12: the push on the face at 2 mm/s against 1 mm/s/N, and an orientation hold in the hole)
# polished by `smp tune` (docs/tuning.md, issue 15) into skills/peg_in_hole_fast.yaml: its
# approach, search and push speeds, the spiral's pitch, the settle time and the drop that means
# "in", searched on 50 training trials whose cell physics is drawn per trial as in
# experiments/physics_peg_in_hole.yaml (seeds 65000-65049), the best checked on 300 held-out
# trials of that distribution (seeds 89000-89299). The skill it starts from was tuned by hand on
# seeds 90000 on and 91000 on, its two hand changes checked on pilot seeds 99700-99999; no person
# or tool tuned on 100000-100999 or 34500-34699.
tune: peg_in_hole_fast
description: >
  The round peg skill's approach, search and push speeds, spiral pitch, settle time and drop
  depth searched for the fastest median insertion, with the cell's physics drawn per trial, at
  least 98 % of the training trials seated and no false goal.
skill: ../skills/peg_in_hole_fast.yaml
world: ../worlds/peg_in_hole.yaml
search:
  approach_speed: {low: 2 mm/s, high: 10 mm/s, scale: log}       # down to the face
  press_speed: {low: 1 mm/s, high: 5 mm/s, scale: log}           # the push once on the face
  search_admittance: {low: 0.5 mm/s/N, high: 2.5 mm/s/N, scale: log}  # its stall: press / this
  settle_time: {low: 0.05 s, high: 0.6 s}                        # the slide down the chamfer
  search_pitch: {low: 0.3 mm, high: 0.7 mm}                      # the spiral's growth per turn
  search_speed: {low: 2 mm/s, high: 8 mm/s, scale: log}          # its path speed
  drop_depth: {low: 0.1 mm, high: 0.35 mm}                       # below the landing: "in" (past a
                                                                 # 10 N/mm grasp's give, issue 35)
  insert_speed: {low: 2 mm/s, high: 10 mm/s, scale: log}         # the push into the hole
training:
  trials: 50
  seed: 65000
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
held_out: {trials: 300, seed: 89000}
objective: median_time
constraint: {success: 0.98, false_goals: 0}
budget: {evaluations: 48, wall_time: 35 min}
optimizer: {algorithm: cmaes, population: 8, seed: 1, step: 0.25}
