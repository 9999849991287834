# A tiny tune for the tuner's tests (tests/montecarlo/tune_run_test.cc, the ctest
# smp_tune_cli): approach_speed of tests/tune_files/fast_peg.yaml, whose time is
# 12 mm / approach_speed: the optimum is the range's top, 100 mm/s (0.135 s).
tune: fast_peg
description: the fastest guarded move down a round hole that still seats
skill: fast_peg.yaml
world: fast_peg_world.yaml
search:
  approach_speed: {low: 10 mm/s, high: 100 mm/s, scale: log}
training:
  trials: 2
  seed: 100
  max_time: 3 s
  parameters:
    start.position_error.x: {uniform: [-0.02 mm, 0.02 mm]}
held_out: {trials: 4, seed: 5000}
objective: median_time
constraint: {success: 1.0, false_goals: 0}
budget: {evaluations: 11}
optimizer: {algorithm: cmaes, population: 5, seed: 3, step: 0.4}
