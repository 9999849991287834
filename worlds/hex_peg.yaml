# Your own part in the cell: a hexagonal shaft into a hex bore described in MJCF
# (worlds/parts/hex_peg.xml: 10 mm across flats, 0.05 mm clearance, 10 mm deep, a 0.5 mm x 45 deg
# chamfer round the mouth), the shaft in a compliant (friction) grasp, a Lord 15/50-class
# force/torque sensor. The cell builds its grasp, sensor and servo around the file's two bodies
# as for the built-in parts (docs/parts.md, "Your own part"). start.position is the tool point
# (the tip site) relative to the mating site, task axes (z up); the bore's flats face task x.
world: hex_peg
seed: 1
part:
  kind: mjcf
  mass: 30 g
mjcf:
  file: parts/hex_peg.xml       # from this file's folder
  plug_body: hex_shaft
  fixture_body: hex_bore
  tip_site: tip
  mating_site: mouth
  depth: 10 mm                  # seated: the tip on the bore's floor
  hole_radius: 5 mm             # the bore's inscribed circle
start:
  # On the bore's axis, the tip 2 mm above the mouth; sweeps/hex_peg.yaml draws the error.
  position: [0, 0, 2 mm]
  position_error: [0, 0, 0]
  rotation_error: [0, 0, 0]
sensor:
  model: lord_15_50
grasp:
  kind: compliant
supervisor:
  # As the other worlds have it: 8 new samples in a row that repeat one (16 ms at 500 Hz) are a
  # frozen sensor.
  max_force: 50 N
  max_torque: 4 N m
  frozen_samples: 8
