# The fast round peg skill (skills/peg_in_hole_fast.yaml) where the cell's physics differs from
# the default world: experiments/physics_peg_in_hole.yaml's ranges (the tune's training
# distribution), on seeds (34500-34699) disjoint from the tune's (65000-65049, 89000-89299) and
# from every earlier run.
sweep: physics_peg_in_hole_fast
description: >
  Round peg in hole, start error as sweeps/peg_in_hole.yaml, and per trial: friction uniform
  0.15-0.5, clearance uniform 0.03-0.08 mm, grasp linear stiffness uniform 10-40 N/mm, part mass
  uniform 20-60 g; the tuned skill.
skill: ../../../../skills/peg_in_hole_fast.yaml
world: ../../../../worlds/peg_in_hole.yaml
trials: 200
seed: 34500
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
  physics.timestep: 1 ms
