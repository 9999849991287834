# The cell of the servo identification run (skills/identify_servo.yaml, docs/identify.md): the
# DE-9 cell of worlds/dconnector_9pin.yaml with the plug's tip 10 mm above the centre of the
# receptacle's mating face, in free air (the run moves it 1.5 mm at most). To fit the cell to
# your robot, run the skill on the robot, then `smp identify TRACE --world` your cell's world.
world: identify_servo
seed: 1
part:
  kind: dsub
dsub:
  shell: E
  clearance: 0.2 mm
start:
  position: [0, 0, 10 mm]
sensor:
  model: lord_15_50
grasp:
  kind: compliant
supervisor:
  max_force: 50 N
  max_torque: 4 N m
  frozen_samples: 8
