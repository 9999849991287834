# A short sweep for the ctest `smp_sweep_rerun_reproduces_a_trial`: 3 trials of 2 s (the edge
# search), each with a drawn start error and a speed that must be quoted for the shell.
sweep: rerun
skill: ../../skills/dconnector_9pin.yaml
trials: 3
seed: 40
max_time: 2 s
parameters:
  start.position_error.x: {uniform: [-1 mm, 1 mm]}
  approach_speed: {grid: [6 mm/s]}
