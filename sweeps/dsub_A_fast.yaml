# The fast DB-25 skill (skills/dconnector_25pin_fast.yaml), unchanged, on the DA-15 (shell A) in
# the fast DB-25's cell (worlds/dconnector_25pin_fast.yaml: the 200 N grip, the 250 N force
# limit), from the start error of sweeps/dsub_A.yaml. Nothing was tuned for the DA-15: the skill
# was tuned on DB-25 trials only (seeds 63000-63059, by hand on 93200-93499 and 96000-96999), and
# one 20-trial pilot of this sweep (seeds 103000-103019) and 40 with the physics drawn
# (103100-103139) checked that it runs. These 1000 seeds (104000-104999) are new.
sweep: dsub_A_fast
description: >
  Fast DA-15 insertion by the fast DB-25 skill, with the start error drawn per trial: position
  error normal about the world's default with 0.5 mm (x, y) and 0.3 mm (z) standard deviation,
  rotation error normal about the default with 0.3 deg standard deviation about each axis.
skill: ../skills/dconnector_25pin_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 1000
seed: 104000
max_time: 30 s
parameters:
  dsub.shell: A
  edge_arm: 12 mm             # the A shell's D is 24.6 mm wide (issue 35), and the width from
  connector_width: 8.65 mm    # where its face lies flat: set on seed 1, fixture 0 and +-1.5 deg
  dsub.clearance: 0.2 mm
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
