# A short sweep for the ctest `smp_sweep_same_results_for_any_jobs`: 3 s of each trial (the
# edge search and the lift), 2 grid points x 3 trials with a drawn start error.
sweep: smoke
skill: ../../skills/dconnector_9pin.yaml
trials: 3
seed: 500
max_time: 3 s
parameters:
  start.position_error.x: {uniform: [-1 mm, 1 mm]}
  start.rotation_error.z: {normal: {mean: 0 deg, std: 0.5 deg}}
  approach_speed: {grid: [5 mm/s, 8 mm/s]}
