# The DC-37 (shell C) by the fast D-sub skill (skills/dsub_fast.yaml) in the fast DB-25's cell
# (worlds/dconnector_25pin_fast.yaml), from the start error of sweeps/dsub_C.yaml, with the C
# shell's numbers below. The DB-25 skill as it is jammed 9 in 1000 and called 7 of them mated
# (experiments/dsub_C_db25_fast.yaml, seeds 106000-106999): a plug caught by one end of the long
# mouth tilts about y through the search's tilt admittance, and goes on tilted. These numbers
# were found by hand on pilot seeds 103300-103899 with the physics drawn; their first held-out
# run (seeds 108000-108999, experiments/results/dsub_C_fast_first/) gave 995/1000 with 4 false
# jams in the retry, and the tighter upright_slack below came from those. These 1000 seeds
# (109000-109999) are new.
sweep: dsub_C_fast
description: >
  Fast DC-37 insertion by the fast D-sub skill, with the start error drawn per trial: position
  error normal about the world's default with 0.5 mm (x, y) and 0.3 mm (z) standard deviation,
  rotation error normal about the default with 0.3 deg standard deviation about each axis.
skill: ../skills/dsub_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 1000
seed: 109000
max_time: 30 s
parameters:
  dsub.shell: C
  edge_arm: 27 mm             # the C shell's D is 54.8 mm wide (issue 35)
  dsub.clearance: 0.2 mm
  # The DC-37's 37 contacts rub up to 122 N (the datasheet's 3.3 N a contact): the floor gate
  # above that and the walls' friction, the push's stall above the gate (15.3 mm/s at 0.0876
  # mm/s/N: 175 N), its guarded limit, and a grip and a force limit to take it.
  floor_force: 150 N
  seat_admittance: 0.0876 mm/s/N
  seat_max_force: 240 N
  grasp.slip_force: 300 N
  supervisor.max_force: 350 N
  # Over the long mouth the pitch about y stays stiff (an end caught on the mouth tilted the
  # plug 3 deg and the push took it in so: 6 jams in 200 pilot trials with 0.1 rad/s/Nm, none
  # with 0), the yaw complies (a long shell leaves little yaw play, as sweeps/dsub_C.yaml), and
  # a turn of the tool by 2 deg in the shell is a jam to back out of (seated plugs turned it at
  # most 1.3 deg in 100 pilot trials; the 7 false goals had turned it 3.4 deg).
  tilt_y_admittance: 0 rad/s/Nm
  search_yaw: 1 rad/s/Nm
  jam_tilt: 2 deg
  # A retry began with the tool as much as 1.9 deg off where the search began (the slack of
  # upright), and a plug that seated then turned the tool 2 deg: 4 false jams in the first 1000
  # held-out trials (seeds 108000-108999). The search's tilt is bounded tighter.
  upright_slack: 0.5 deg
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
