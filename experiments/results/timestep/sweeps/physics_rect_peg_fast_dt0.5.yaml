# The fast square peg skill (skills/rect_peg_fast.yaml) where the cell's physics differs from the
# default world: experiments/physics_rect_peg.yaml's ranges (the tune's training distribution),
# on seeds disjoint from the tune's (64000-64049, 88000-88299) and from every earlier run.
sweep: physics_rect_peg_fast
description: >
  Square peg in hole, start error as sweeps/rect_peg.yaml, and per trial: friction uniform
  0.15-0.5, clearance uniform 0.03-0.08 mm, grasp linear stiffness uniform 10-40 N/mm, part mass
  uniform 20-60 g; the tuned skill.
skill: ../../../../skills/rect_peg_fast.yaml
world: ../../../../worlds/rect_peg.yaml
trials: 200
seed: 34300
max_time: 40 s
parameters:
  start.position_error.x: {uniform: [-2 mm, 2 mm]}
  start.position_error.y: {uniform: [-2 mm, 2 mm]}
  start.rotation_error.x: {uniform: [-1 deg, 1 deg]}
  start.rotation_error.y: {uniform: [-1 deg, 1 deg]}
  part.friction: {uniform: [0.15, 0.5]}
  rect_peg.clearance: {uniform: [0.03 mm, 0.08 mm]}
  grasp.linear_stiffness: {uniform: [10 N/mm, 40 N/mm]}
  part.mass: {uniform: [20 g, 60 g]}
  physics.timestep: 0.5 ms
