# The fast square peg skill (skills/rect_peg_fast.yaml, found by tunes/rect_peg_fast.yaml) on
# 1000 held-out trials from sweeps/rect_peg.yaml's start distribution in the default cell: seeds
# disjoint from the tune's training (64000-64049) and held-out check (88000-88299) and from
# every pilot of the skill it started from.
sweep: rect_peg_fast
description: >
  10 x 10 mm square peg, 0.05 mm clearance, 0.5 mm x 45 deg hole chamfer, starting 2 mm above
  the mating face with a lateral error uniform in [-2 mm, 2 mm] in x and y and a tilt uniform in
  [-1 deg, 1 deg] about x and y; the tuned skill.
skill: ../../../../skills/rect_peg_fast.yaml
world: ../../../../worlds/rect_peg.yaml
trials: 1000
seed: 87000
max_time: 40 s
parameters:
  start.position_error.x: {uniform: [-2 mm, 2 mm]}
  start.position_error.y: {uniform: [-2 mm, 2 mm]}
  start.rotation_error.x: {uniform: [-1 deg, 1 deg]}
  start.rotation_error.y: {uniform: [-1 deg, 1 deg]}
  physics.timestep: 0.5 ms
