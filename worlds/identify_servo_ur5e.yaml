# The identification cell on the UR5e (skills/identify_servo.yaml, docs/identify.md): the DE-9
# cell of worlds/dconnector_9pin_ur5e.yaml (its arm, its e-Series sensor, its grip) with the plug's
# tip 10 mm above the centre of the receptacle's mating face, in free air. `smp ursim` serves it
# for the identification run over UR's protocols; `smp identify --world` it fits the arm's
# joint bandwidth and the latency to that run.
world: identify_servo_ur5e
seed: 1
robot: ur5e
arm:
  base_position: [-600 mm, -140 mm, 0 mm]
  base_yaw: 180 deg
  joint_bandwidth: 25 Hz
  joint_damping_ratio: 1
part:
  kind: dsub
dsub:
  shell: E
  clearance: 0.2 mm
start:
  position: [0, 0, 10 mm]
sensor:
  model: ur_eseries
grasp:
  kind: compliant
  slip_force: 120 N
  slip_torque: 1 N m
supervisor:
  max_force: 150 N
  max_torque: 4 N m
  frozen_samples: 8
