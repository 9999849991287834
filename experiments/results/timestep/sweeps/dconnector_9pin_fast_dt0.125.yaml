# The fast DE-9 skill (skills/dconnector_9pin_fast.yaml, polished by `smp tune
# tunes/dconnector_9pin_fast.yaml`) in its cell (worlds/dconnector_9pin_fast.yaml) on the start
# error of sweeps/dconnector_9pin.yaml: 1000 held-out trials on seeds 79000-79999, which neither
# the tuner nor a person tuned on (the tune trained on 62000-62059 with the cell's physics drawn,
# and checked itself on seeds 75000-75499; the hand-set approach speed was piloted on 93500-93559
# and 94000-94199). Seeds 74000-74999 held out the skill before that change (docs/results.md).
sweep: dconnector_9pin_fast
description: >
  Fast DE-9 insertion with the start error drawn per trial: position error normal about the
  world's default with 0.5 mm (x, y) and 0.3 mm (z) standard deviation, rotation error normal
  about the default with 0.3 deg standard deviation about each axis.
skill: ../../../../skills/dconnector_9pin_fast.yaml
world: ../../../../worlds/dconnector_9pin_fast.yaml
trials: 1000
seed: 79000
max_time: 30 s
parameters:
  dsub.clearance: 0.2 mm
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
  physics.timestep: 0.125 ms
