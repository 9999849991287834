# The paper's Figure 6 (section 5.2) with the fast DE-9 skill (issue 15): the goal transition off,
# so that the seat push and the x dither go on after mating, in a cell whose pins rub as the
# datasheet allows (Harting's D-sub catalogue: a 9-way mates at up to 30 N, 3.3 N a contact) or as
# the simulation's default (0.5 N), against the friction hold of the grip, from the light
# two-finger grip of worlds/dconnector_9pin.yaml (30 N) to the pneumatic one of
# worlds/dconnector_9pin_fast.yaml (120 N). Does the part slip in the grasp and get "worked off",
# as the paper saw? 3 trials a cell (the start error drawn as in sweeps/, seeds 51000 on).
sweep: fig6_grip_fast
skill: ../skills/dconnector_9pin_fast.yaml
world: ../worlds/dconnector_9pin_fast.yaml
trials: 3
seed: 51000
max_time: 30 s
parameters:
  goal_detection: false
  grasp.slip_force: {grid: [30 N, 45 N, 60 N, 90 N, 120 N]}
  dsub.pin_force_per_contact: {grid: [0.5 N, 3.3 N]}
  start.position_error.x: {normal: {mean: 0.6 mm, std: 0.5 mm}}
  start.position_error.y: {normal: {mean: 0.4 mm, std: 0.5 mm}}
  start.position_error.z: {normal: {mean: 0.3 mm, std: 0.3 mm}}
  start.rotation_error.x: {normal: {mean: 0.3 deg, std: 0.3 deg}}
  start.rotation_error.y: {normal: {mean: -0.2 deg, std: 0.3 deg}}
  start.rotation_error.z: {normal: {mean: 0.5 deg, std: 0.3 deg}}
