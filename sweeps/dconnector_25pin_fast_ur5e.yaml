# The fast DB-25 skill (skills/dconnector_25pin_fast.yaml) on the UR5e: its world
# (worlds/dconnector_25pin_ur5e.yaml, the e-series' own force/torque sensor) with the start error
# of sweeps/dconnector_25pin_fast.yaml. In the cell, lockstep: `smp sweep
# sweeps/dconnector_25pin_fast_ur5e.yaml`; over UR's protocols in real time, each trial on an
# emulated controller with the driver against it: `smp sweep sweeps/dconnector_25pin_fast_ur5e.yaml
# --ursim robots/ur5e_ursim.yaml -j 2` (docs/hardware-ur.md). 200 trials on seeds 133000-133199,
# which nothing was tuned or tried on: the skill was tuned on the ideal servo; the UR5e worlds were
# tried on seeds 1-20 and 101-120, the fault campaign ran on 5001-5200, and the first run of this
# file, on seeds 131000-131199, led to the skill's contact_force and floor_travel
# (docs/hardware-ur.md). Those runs set connector_width: 8.834 mm, the arm's then (its tool stops
# where its set point does, where the ideal servo's coasted 0.49 mm on); since issue 35 the skill
# counts its edge search to where the tool comes to rest and from where the plug's face lies flat
# on the wall, the same place on the servo and the arm, so its own width serves both and the
# override is gone (8.834 mm would now carry the tip 0.23 mm past the centre).
sweep: dconnector_25pin_fast_ur5e
description: >
  Fast DB-25 insertion by a UR5e, the start error drawn per trial as
  sweeps/dconnector_25pin_fast.yaml draws it: position error normal about the world's default with
  0.5 mm (x, y) and 0.3 mm (z) standard deviation, rotation error normal about the default with
  0.3 deg about each axis.
skill: ../skills/dconnector_25pin_fast.yaml
world: ../worlds/dconnector_25pin_ur5e.yaml
trials: 200
seed: 133000
max_time: 30 s
parameters:
  dsub.clearance: 0.2 mm
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
