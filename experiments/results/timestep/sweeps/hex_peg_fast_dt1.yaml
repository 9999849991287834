# The fast square peg skill (skills/rect_peg_fast.yaml, found by tunes/rect_peg_fast.yaml on the
# square peg) on the hexagonal shaft of worlds/hex_peg.yaml, a part it was never tuned on: the
# skill file unchanged, from sweeps/hex_peg.yaml's start distribution, on 1000 trials whose seeds
# (101000-101999) no person or tool tuned or piloted on.
sweep: hex_peg_fast
description: >
  Hexagonal shaft 10 mm across flats, 0.05 mm clearance, from an MJCF file, starting 2 mm above
  the mouth with a lateral error uniform in [-2 mm, 2 mm] in x and y and a tilt uniform in
  [-1 deg, 1 deg] about x and y; skills/rect_peg_fast.yaml as it is.
skill: ../../../../skills/rect_peg_fast.yaml
world: ../../../../worlds/hex_peg.yaml
trials: 1000
seed: 101000
max_time: 40 s
parameters:
  start.position_error.x: {uniform: [-2 mm, 2 mm]}
  start.position_error.y: {uniform: [-2 mm, 2 mm]}
  start.rotation_error.x: {uniform: [-1 deg, 1 deg]}
  start.rotation_error.y: {uniform: [-1 deg, 1 deg]}
  physics.timestep: 1 ms
