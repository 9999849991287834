# Tutorial step 5 (docs/tutorial.md): measure step 4's skill over 20 trials, 10 with the one-sided
# x dither (phase 0) and 10 with the one that swings either side (90 deg), each trial with its own
# start error drawn as sweeps/dconnector_9pin.yaml draws it, and its own sensor noise.
sweep: tutorial_step5
description: >
  Step 4's skill in the DE-9 cell, the x dither's phase 0 or 90 deg, 10 trials each; start
  position error normal about the world's default with 0.5 mm (x, y) and 0.3 mm (z) standard
  deviation, rotation error normal about the default with 0.3 deg about each axis.
skill: step4_dither_phase.yaml
world: ../../worlds/dconnector_9pin.yaml
trials: 10                    # per grid point: 20 in all
seed: 10000                   # trial i runs with seed + i
max_time: 60 s                # the states' limits add up to more
parameters:
  wiggle_phase: {grid: [0 deg, 90 deg]}
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
