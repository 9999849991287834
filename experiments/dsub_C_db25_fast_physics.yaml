# The fast DB-25 skill with experiments/dsub_C_db25_fast.yaml's firmer seat push on the DC-37
# (shell C) where the cell's physics differs: the ranges of
# sweeps/dconnector_25pin_fast_physics.yaml, the pins' friction from 0.25 N a contact up to the
# datasheet's (Harting: about 3.3 N a contact, 122 N for a 37-way). Seeds 107000-107499 are new
# (the pilot: 103200-103239). It missed the bar; skills/dsub_fast.yaml and sweeps/dsub_C_fast*.yaml
# are what followed.
sweep: dsub_C_db25_fast_physics
description: >
  Fast DC-37 insertion by the fast DB-25 skill with a firmer seat push, with the cell's physics
  and the start error drawn per trial.
skill: ../skills/dconnector_25pin_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 500
seed: 107000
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
  part.friction: {uniform: [0.15, 0.5]}
  dsub.clearance: {uniform: [0.1 mm, 0.3 mm]}
  part.mass: {uniform: [15 g, 100 g]}
  grasp.linear_stiffness: {uniform: [10000 N/m, 40000 N/m]}
  grasp.angular_stiffness: {uniform: [10 N m/rad, 40 N m/rad]}
  dsub.pin_force_per_contact: {uniform: [0.25 N, 3.3 N]}
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
