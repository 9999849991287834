# The fast square peg skill (skills/rect_peg_fast.yaml, unchanged; tuned on the square peg only)
# on the hexagonal shaft where the cell's physics differs from the default world: the square
# peg's ranges (experiments/physics_rect_peg_fast.yaml) for the fields the MJCF world has:
# friction, the grasp's stiffness and the part's mass. The clearance is not drawn: it is the
# geometry of worlds/parts/hex_peg.xml (0.05 mm across flats), and the mjcf section has no
# clearance field. Seeds 34700-34899, new.
sweep: physics_hex_peg_fast
description: >
  Hex shaft in its bore, start error as sweeps/hex_peg.yaml, and per trial: friction uniform
  0.15-0.5, grasp linear stiffness uniform 10-40 N/mm, part mass uniform 20-60 g (clearance
  fixed at 0.05 mm by the MJCF geometry); skills/rect_peg_fast.yaml as it is.
skill: ../../../../skills/rect_peg_fast.yaml
world: ../../../../worlds/hex_peg.yaml
trials: 200
seed: 34700
max_time: 40 s
parameters:
  start.position_error.x: {uniform: [-2 mm, 2 mm]}
  start.position_error.y: {uniform: [-2 mm, 2 mm]}
  start.rotation_error.x: {uniform: [-1 deg, 1 deg]}
  start.rotation_error.y: {uniform: [-1 deg, 1 deg]}
  part.friction: {uniform: [0.15, 0.5]}
  grasp.linear_stiffness: {uniform: [10 N/mm, 40 N/mm]}
  part.mass: {uniform: [20 g, 60 g]}
  physics.timestep: 1 ms
