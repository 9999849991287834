# A sweep that draws a key the world does not have (the hex world's clearance is its MJCF's):
# `smp validate` must refuse it at the key, as the sweep itself would on its first trial.
sweep: unknown_swept_key
skill: ../../../skills/rect_peg_fast.yaml
world: ../../../worlds/hex_peg.yaml
trials: 2
seed: 1
max_time: 5 s
parameters:
  part.friction: {uniform: [0.15, 0.5]}
  mjcf.clearance: {uniform: [0.03 mm, 0.08 mm]}
