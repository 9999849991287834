# The fast DB-25 skill (skills/dconnector_25pin_fast.yaml) on the DC-37 (shell C) in the fast
# DB-25's cell (worlds/dconnector_25pin_fast.yaml), from the start error of sweeps/dsub_C.yaml,
# with the seat push, its floor gate and the grip raised for the DC-37's mating force (below).
# These were set from the datasheet, not tuned; the skill's other numbers were tuned on DB-25
# trials only (seeds 63000-63059, by hand on 93200-93499 and 96000-96999). A 20-trial pilot with
# the DB-25's values (seeds 103000-103019) and 40 with these and the physics drawn
# (103200-103239) checked that it runs. These 1000 seeds (106000-106999) are new. It missed the
# bar (7 false goals); skills/dsub_fast.yaml and sweeps/dsub_C_fast*.yaml are what followed.
sweep: dsub_C_db25_fast
description: >
  Fast DC-37 insertion by the fast DB-25 skill with a firmer seat push, with the start error
  drawn per trial: position error normal about the world's default with 0.5 mm (x, y) and 0.3 mm
  (z) standard deviation, rotation error normal about the default with 0.3 deg standard
  deviation about each axis.
skill: ../skills/dconnector_25pin_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 1000
seed: 106000
max_time: 30 s
parameters:
  dsub.shell: C
  edge_arm: 27 mm             # the C shell's D is 54.8 mm wide (issue 35)
  # The DC-37's 37 contacts rub up to 122 N (the datasheet's 3.3 N a contact): the floor gate
  # above that and the walls' friction, the push's stall above the gate (15.3 mm/s at 0.0876
  # mm/s/N: 175 N), its guarded limit, and a grip and a force limit to take it.
  floor_force: 150 N
  seat_admittance: 0.0876 mm/s/N
  seat_max_force: 240 N
  grasp.slip_force: 300 N
  supervisor.max_force: 350 N
  dsub.clearance: 0.2 mm
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
