# The DD-50 (shell D: three rows of contacts, a shell 2.8 mm taller than the others) by the fast
# D-sub skill (skills/dsub_fast.yaml) in the fast DB-25's cell (worlds/dconnector_25pin_fast.yaml),
# from the start error of sweeps/dsub_D.yaml, with the D shell's numbers below. The fast DB-25
# skill as it is seated 3 of 20 in a pilot (seeds 103000 on): its edge search left the plug off
# the taller mouth. These numbers were found by hand on pilot seeds 103700-103899 with the physics
# drawn (the C shell's on 103300-103899); these 1000 seeds (110000-110999) are new.
sweep: dsub_D_fast
description: >
  Fast DD-50 insertion by the fast D-sub skill, with the start error drawn per trial: position
  error normal about the world's default with 0.5 mm (x, y) and 0.3 mm (z) standard deviation,
  rotation error normal about the default with 0.3 deg standard deviation about each axis.
skill: ../skills/dsub_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 1000
seed: 110000
max_time: 30 s
parameters:
  dsub.shell: D
  dsub.clearance: 0.2 mm
  # The taller shell (as sweeps/dsub_D.yaml): the edge search's travel after contact lost is
  # 2.7 mm longer to reach the mouth's centre, and the plug starts 2 mm further out.
  connector_width: 11.4 mm    # from where the face lies flat (issue 35; 11.114 mm before)
  edge_arm: 26 mm             # the D shell's D is 52.2 mm wide
  start.position.y: -14 mm
  # The DD-50's 50 contacts rub up to 165 N (the datasheet's 3.3 N a contact): the floor gate
  # above that and the walls' friction, the push's stall above the gate (15.3 mm/s at 0.0667
  # mm/s/N: 230 N), its guarded limit and reach (a 10 kN/m grasp gives 20 mm at 195 N: 15 of 200
  # pilot trials stopped short of the gate at the default 20 mm), and a grip and a force limit to
  # take it.
  floor_force: 195 N
  seat_admittance: 0.0667 mm/s/N
  seat_max_force: 300 N
  seat_reach: 35 mm
  grasp.slip_force: 400 N
  supervisor.max_force: 450 N
  # As the DC-37's (sweeps/dsub_C_fast.yaml): the pitch about y stiff over the long mouth, the
  # yaw compliant, the search's tilt bounded to 0.5 deg, a 2 deg turn in the shell a jam to back
  # out of; and the push must go 2.5 mm below where it landed before the plug counts as in (at
  # 1.5 mm an end of the plug dipped into the mouth 2.7 mm off in x passed for in, and the seat
  # push jammed it: 2 of 400 DC-37 pilot trials, none at 2.5 mm).
  tilt_y_admittance: 0 rad/s/Nm
  search_yaw: 1 rad/s/Nm
  jam_tilt: 2 deg
  upright_slack: 0.5 deg
  entry_depth: 2.5 mm
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
