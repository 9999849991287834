# The fast DE-9 skill where the cell's physics differs from the defaults (issue 15): friction,
# clearance, the part's mass, the grasp's stiffness (half to twice the default) and the pins'
# friction (0.25 N a contact up to the datasheet's mating force, Harting's D-sub catalogue: a 9-way
# < 30 N, 3.3 N a contact) drawn per trial with the start error of sweeps/dconnector_9pin.yaml, on
# seeds 80000-80499 that nothing was tuned on. tunes/dconnector_9pin_fast.yaml trained on this
# distribution (seeds 62000-62059) and checked its best on 75000-75499, before the approach speed
# was set by hand (piloted on 93500-93559 and 94000-94199).
sweep: dconnector_9pin_fast_physics
description: >
  Fast DE-9 insertion with the cell's physics and the start error drawn per trial.
skill: ../../../../skills/dconnector_9pin_fast.yaml
world: ../../../../worlds/dconnector_9pin_fast.yaml
trials: 500
seed: 80000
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
