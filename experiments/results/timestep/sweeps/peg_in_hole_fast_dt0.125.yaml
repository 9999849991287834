# The fast round peg skill (skills/peg_in_hole_fast.yaml, found by tunes/peg_in_hole_fast.yaml)
# on 1000 held-out trials from sweeps/peg_in_hole.yaml's start distribution in the default cell:
# seeds (100000-100999) disjoint from the tune's training (65000-65049) and held-out check
# (89000-89299) and from every pilot of the skill it started from.
sweep: peg_in_hole_fast
description: >
  10 mm round peg, 0.05 mm clearance, 0.5 mm x 45 deg hole chamfer, starting 2 mm above the
  mating face with a lateral error uniform in [-2 mm, 2 mm] in x and y and a tilt uniform in
  [-1 deg, 1 deg] about x and y; the tuned skill.
skill: ../../../../skills/peg_in_hole_fast.yaml
world: ../../../../worlds/peg_in_hole.yaml
trials: 1000
seed: 100000
max_time: 40 s
parameters:
  start.position_error.x: {uniform: [-2 mm, 2 mm]}
  start.position_error.y: {uniform: [-2 mm, 2 mm]}
  start.rotation_error.x: {uniform: [-1 deg, 1 deg]}
  start.rotation_error.y: {uniform: [-1 deg, 1 deg]}
  physics.timestep: 0.125 ms
