# The fast DB-25 skill where the cell's physics differs from the defaults (issue 15): friction,
# clearance, the part's mass, the grasp's stiffness (half to twice the default) and the pins'
# friction (0.25 N a contact up to the datasheet's mating force, Harting's D-sub catalogue: a 25-way
# < 83 N, 3.3 N a contact) drawn per trial with the start error of sweeps/dconnector_25pin.yaml, on
# seeds 82000-82499 that nothing was tuned on. tunes/dconnector_25pin_fast.yaml trained on this
# distribution (seeds 63000-63059) and checked its best on seeds 77000-77499: 4 false goals there
# changed the skill (its widened search no longer pushes firmer; piloted on seeds 93200-93499).
# Seeds 78000-78499 held it out before its tilt test (jam_tilt, piloted on 96000-96999).
sweep: dconnector_25pin_fast_physics
description: >
  Fast DB-25 insertion with the cell's physics and the start error drawn per trial.
skill: ../../../../skills/dconnector_25pin_fast.yaml
world: ../../../../worlds/dconnector_25pin_fast.yaml
trials: 500
seed: 82000
max_time: 30 s
parameters:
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
  physics.timestep: 0.5 ms
