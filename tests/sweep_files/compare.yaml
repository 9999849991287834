# A short sweep for the ctest `smp_sweep_compare`: 4 trials of the fast DE-9, 3 s each, the start
# error drawn.
sweep: compare
skill: ../../skills/dconnector_9pin_fast.yaml
world: ../../worlds/dconnector_9pin_fast.yaml
trials: 4
seed: 700
max_time: 3 s
parameters:
  start.position_error.x: {uniform: [-1 mm, 1 mm]}
  physics.timestep: 0.25 ms
