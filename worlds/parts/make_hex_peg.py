#!/usr/bin/env python3
"""Writes hex_peg.xml: a hexagonal shaft into a hex bore, as a user would describe a part of
their own in MJCF (part.kind: mjcf, worlds/hex_peg.yaml). Run it from anywhere; it writes
beside itself. Numbers in metres.

Plug: a hexagonal prism 10 mm across flats, 20 mm long, its flats facing +-x at 0, 60, 120 deg.
Fixture: a blind hex bore 10.05 mm across flats (0.05 mm clearance), 10 mm deep, a 0.5 mm x
45 deg chamfer round its mouth, walls 2 mm thick, a 2 mm floor. Each of the six walls is one
sector of the hexagonal ring (a convex mesh), cut in two along z: the chamfer and the wall below.
"""
import math
import pathlib

ACROSS = 10e-3            # peg, across flats
CLEARANCE = 0.05e-3       # total, across flats
DEPTH = 10e-3             # of the bore, from the mouth to the floor
LENGTH = 20e-3            # of the peg
CHAMFER = 0.5e-3          # width = depth of the 45 deg chamfer
WALL = 2e-3               # wall thickness, normal to each flat
FLOOR = 2e-3              # below the bore's floor

T30 = math.tan(math.radians(30))


def f(x):
    return f"{0.0 if abs(x) < 1e-15 else x:.9g}"


def rot(apothem_point, k):
    """A point (r along the flat's normal, s along the flat, z) of side k to (x, y, z)."""
    r, s, z = apothem_point
    a = math.radians(60 * k)
    return (r * math.cos(a) - s * math.sin(a), r * math.sin(a) + s * math.cos(a), z)


def sector(r_in_bottom, r_in_top, r_out, z_bottom, z_top, k):
    """The convex sector of side k between two depths: its inner face from r_in_bottom (at
    z_bottom) to r_in_top (at z_top), its outer face at r_out; the sides on the sector's edges."""
    points = []
    for r, z in ((r_in_bottom, z_bottom), (r_out, z_bottom), (r_in_top, z_top), (r_out, z_top)):
        for side in (-1, 1):
            points.append(rot((r, side * r * T30, z), k))
    return " ".join(" ".join(f(c) for c in p) for p in points)


a_peg = ACROSS / 2
a_hole = (ACROSS + CLEARANCE) / 2
r_peg = a_peg / math.cos(math.radians(30))  # the peg's corners, at 30 + 60 k deg
peg_vertices = " ".join(
    f"{f(r_peg * math.cos(math.radians(30 + 60 * k)))} "
    f"{f(r_peg * math.sin(math.radians(30 + 60 * k)))} {f(z)}"
    for k in range(6) for z in (0.0, LENGTH))

assets, walls = [], []
for k in range(6):
    assets.append(f'    <mesh name="chamfer{k}" vertex="'
                  f'{sector(a_hole, a_hole + CHAMFER, a_hole + WALL, -CHAMFER, 0.0, k)}"/>')
    assets.append(f'    <mesh name="wall{k}" vertex="'
                  f'{sector(a_hole, a_hole, a_hole + WALL, -DEPTH, -CHAMFER, k)}"/>')
    walls.append(f'      <geom name="chamfer{k}" type="mesh" mesh="chamfer{k}"/>')
    walls.append(f'      <geom name="wall{k}" type="mesh" mesh="wall{k}"/>')
outer = (a_hole + WALL) / math.cos(math.radians(30))  # the ring's outer corners

xml = f"""<!-- A hexagonal shaft into a hex bore: 10 mm across flats, 0.05 mm clearance, 10 mm deep,
     a 0.5 mm x 45 deg chamfer round the mouth. Written by make_hex_peg.py (its docstring has
     the numbers); worlds/hex_peg.yaml puts it in the cell. The cell reads the two bodies and
     their sites (docs/parts.md, "Your own part"):
       plug body "hex_shaft", site "tip": the centre of its tip face, z up along the shaft;
       fixture body "hex_bore", site "mouth": the centre of the bore's mouth, z out of the bore.
     The floor plane, the shaft's free joint and the marker (a visual geom: no contype,
     conaffinity or density) are for viewing this file on its own (MuJoCo's simulate); the
     cell leaves them out. -->
<mujoco model="hex_peg">
  <compiler angle="degree"/>
  <asset>
    <mesh name="hex_prism" vertex="{peg_vertices}"/>
{chr(10).join(assets)}
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0.1 0.1 0.01"/>
    <body name="hex_bore" pos="0 0 {f(FLOOR + DEPTH)}">
      <site name="mouth" pos="0 0 0"/>
{chr(10).join(walls)}
      <geom name="floor_plate" type="cylinder" size="{f(outer)} {f(FLOOR / 2)}" pos="0 0 {f(-DEPTH - FLOOR / 2)}"/>
    </body>
    <body name="hex_shaft" pos="0 0 {f(FLOOR + DEPTH + 5e-3)}">
      <freejoint/>
      <geom name="shaft" type="mesh" mesh="hex_prism"/>
      <geom name="marker" type="sphere" size="0.001" pos="{f(a_peg)} 0 {f(LENGTH - 2e-3)}" contype="0" conaffinity="0" density="0" rgba="1 0 0 1"/>
      <site name="tip" pos="0 0 0"/>
    </body>
  </worldbody>
</mujoco>
"""
(pathlib.Path(__file__).parent / "hex_peg.xml").write_text(xml)
