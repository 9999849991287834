# The fast DB-25 skill (skills/dconnector_25pin_fast.yaml, polished by `smp tune
# tunes/dconnector_25pin_fast.yaml`) in its cell (worlds/dconnector_25pin_fast.yaml) on the start
# error of sweeps/dconnector_25pin.yaml: 1000 held-out trials on seeds 81000-81999, which neither
# the tuner nor a person tuned on (the tune trained on 63000-63059 with the cell's physics drawn,
# and checked itself on seeds 77000-77499). Seeds 76000-76999 held out the skill before its tilt
# test (jam_tilt), which their one false goal, trial 616, led to (piloted on 96000-96999).
sweep: dconnector_25pin_fast
description: >
  Fast DB-25 insertion with the start error drawn per trial: position error normal about the
  world's default with 0.5 mm (x, y) and 0.3 mm (z) standard deviation, rotation error normal
  about the default with 0.3 deg standard deviation about each axis.
skill: ../../../../skills/dconnector_25pin_fast.yaml
world: ../../../../worlds/dconnector_25pin_fast.yaml
trials: 1000
seed: 81000
max_time: 30 s
parameters:
  dsub.clearance: 0.2 mm
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
  physics.timestep: 0.5 ms
