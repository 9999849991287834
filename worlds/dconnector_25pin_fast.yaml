# The DB-25 cell of the fast skill (skills/dconnector_25pin_fast.yaml, issue 15): the cell of
# worlds/dconnector_25pin.yaml with what a cell that pushes a D-sub home past its pins' friction
# would use. The datasheet's mating force of a 25-way is up to 83 N (Harting's D-sub catalogue,
# 3.3 N a contact); the skill's seat push stalls at 123 N, so:
# - the grip holds 200 N before the plug slides in the jaws (a pneumatic parallel gripper closing
#   at 250 N on rubber pads, friction 0.4, two jaws: 2 x 0.4 x 250 N) and 1.5 N m before it
#   turns (the default hold, 30 N and 0.6 N m, is a light two-finger grip);
# - the supervisor stops above 250 N (the default 50 N is below the seat push).
world: dconnector_25pin_fast
seed: 1
part:
  kind: dsub
dsub:
  shell: B
  clearance: 0.2 mm
  pin_friction_stiffness: 200000 N/m  # the pins reach the datasheet's 83 N within 0.42 mm (at the
                                      # default 20000 N/m it needs 4.1 mm, more than the 3 mm
                                      # they engage: the plug never felt more than about 60 N)
start:
  # As worlds/dconnector_25pin.yaml: beside the receptacle toward -y, the plug's tip 2 mm below
  # the mating face.
  position: [0, -12 mm, -2 mm]
  position_error: [0.6 mm, 0.4 mm, 0.3 mm]
  rotation_error: [0.3 deg, -0.2 deg, 0.5 deg]
sensor:
  model: lord_15_50
grasp:
  kind: compliant
  slip_force: 200 N
  slip_torque: 1.5 N m
supervisor:
  max_force: 250 N
  max_torque: 4 N m
  frozen_samples: 8
