# The fast DE-9 skill with the lateral start error drawn wide, uniform over +-2.5 mm in x and y,
# for examples/python/success_vs_start_error.py: where its search stops finding the hole.
sweep: dconnector_9pin_fast_wide_error
description: >
  Fast DE-9 insertion from a lateral start error uniform over -2.5 to 2.5 mm in x and in y.
skill: ../../skills/dconnector_9pin_fast.yaml
world: ../../worlds/dconnector_9pin_fast.yaml
trials: 80
seed: 95000
max_time: 30 s
parameters:
  dsub.clearance: 0.2 mm
  start.position_error.x: {uniform: [-2.5 mm, 2.5 mm]}
  start.position_error.y: {uniform: [-2.5 mm, 2.5 mm]}
