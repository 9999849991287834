# The fast DB-25 skill, unchanged, on the DA-15 (shell A) where the cell's physics differs: the
# ranges of sweeps/dconnector_25pin_fast_physics.yaml, the pins' friction from 0.25 N a contact
# up to the datasheet's (Harting: about 3.3 N a contact, 50 N for a 15-way). Seeds 105000-105499
# are new (the pilot: 103100-103139).
sweep: dsub_A_fast_physics
description: >
  Fast DA-15 insertion by the fast DB-25 skill with the cell's physics and the start error drawn
  per trial.
skill: ../skills/dconnector_25pin_fast.yaml
world: ../worlds/dconnector_25pin_fast.yaml
trials: 500
seed: 105000
max_time: 30 s
parameters:
  dsub.shell: A
  edge_arm: 12 mm             # the A shell's D is 24.6 mm wide (issue 35), and the width from
  connector_width: 8.65 mm    # where its face lies flat: set on seed 1, fixture 0 and +-1.5 deg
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
