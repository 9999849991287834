<!-- A hexagonal shaft into a hex bore: 10 mm across flats, 0.05 mm clearance, 10 mm deep,
     a 0.5 mm x 45 deg chamfer round the mouth. Written by make_hex_peg.py (its docstring has
     the numbers); worlds/hex_peg.yaml puts it in the cell. The cell reads the two bodies and
     their sites (docs/parts.md, "Your own part"):
       plug body "plug", site "tip": the centre of its tip face, z up along the shaft;
       fixture body "fixture", site "mating": the centre of the bore's mouth, z out of the bore.
     The floor plane, the shaft's free joint and the visual marker are for viewing this file
     on its own (MuJoCo's simulate); the cell leaves them out. -->
<mujoco model="hex_peg">
  <compiler angle="degree"/>
  <asset>
    <mesh name="hex_prism" vertex="0.005 0.00288675135 0 0.005 0.00288675135 0.02 0 0.00577350269 0 0 0.00577350269 0.02 -0.005 0.00288675135 0 -0.005 0.00288675135 0.02 -0.005 -0.00288675135 0 -0.005 -0.00288675135 0.02 0 -0.00577350269 0 0 -0.00577350269 0.02 0.005 -0.00288675135 0 0.005 -0.00288675135 0.02"/>
    <mesh name="chamfer0" vertex="0.005025 -0.0029011851 -0.0005 0.005025 0.0029011851 -0.0005 0.007025 -0.00405588564 -0.0005 0.007025 0.00405588564 -0.0005 0.005525 -0.00318986024 0 0.005525 0.00318986024 0 0.007025 -0.00405588564 0 0.007025 0.00405588564 0"/>
    <mesh name="wall0" vertex="0.005025 -0.0029011851 -0.01 0.005025 0.0029011851 -0.01 0.007025 -0.00405588564 -0.01 0.007025 0.00405588564 -0.01 0.005025 -0.0029011851 -0.0005 0.005025 0.0029011851 -0.0005 0.007025 -0.00405588564 -0.0005 0.007025 0.00405588564 -0.0005"/>
    <mesh name="chamfer1" vertex="0.005025 0.0029011851 -0.0005 0 0.00580237021 -0.0005 0.007025 0.00405588564 -0.0005 0 0.00811177128 -0.0005 0.005525 0.00318986024 0 0 0.00637972047 0 0.007025 0.00405588564 0 0 0.00811177128 0"/>
    <mesh name="wall1" vertex="0.005025 0.0029011851 -0.01 0 0.00580237021 -0.01 0.007025 0.00405588564 -0.01 0 0.00811177128 -0.01 0.005025 0.0029011851 -0.0005 0 0.00580237021 -0.0005 0.007025 0.00405588564 -0.0005 0 0.00811177128 -0.0005"/>
    <mesh name="chamfer2" vertex="0 0.00580237021 -0.0005 -0.005025 0.0029011851 -0.0005 0 0.00811177128 -0.0005 -0.007025 0.00405588564 -0.0005 0 0.00637972047 0 -0.005525 0.00318986024 0 0 0.00811177128 0 -0.007025 0.00405588564 0"/>
    <mesh name="wall2" vertex="0 0.00580237021 -0.01 -0.005025 0.0029011851 -0.01 0 0.00811177128 -0.01 -0.007025 0.00405588564 -0.01 0 0.00580237021 -0.0005 -0.005025 0.0029011851 -0.0005 0 0.00811177128 -0.0005 -0.007025 0.00405588564 -0.0005"/>
    <mesh name="chamfer3" vertex="-0.005025 0.0029011851 -0.0005 -0.005025 -0.0029011851 -0.0005 -0.007025 0.00405588564 -0.0005 -0.007025 -0.00405588564 -0.0005 -0.005525 0.00318986024 0 -0.005525 -0.00318986024 0 -0.007025 0.00405588564 0 -0.007025 -0.00405588564 0"/>
    <mesh name="wall3" vertex="-0.005025 0.0029011851 -0.01 -0.005025 -0.0029011851 -0.01 -0.007025 0.00405588564 -0.01 -0.007025 -0.00405588564 -0.01 -0.005025 0.0029011851 -0.0005 -0.005025 -0.0029011851 -0.0005 -0.007025 0.00405588564 -0.0005 -0.007025 -0.00405588564 -0.0005"/>
    <mesh name="chamfer4" vertex="-0.005025 -0.0029011851 -0.0005 0 -0.00580237021 -0.0005 -0.007025 -0.00405588564 -0.0005 0 -0.00811177128 -0.0005 -0.005525 -0.00318986024 0 0 -0.00637972047 0 -0.007025 -0.00405588564 0 0 -0.00811177128 0"/>
    <mesh name="wall4" vertex="-0.005025 -0.0029011851 -0.01 0 -0.00580237021 -0.01 -0.007025 -0.00405588564 -0.01 0 -0.00811177128 -0.01 -0.005025 -0.0029011851 -0.0005 0 -0.00580237021 -0.0005 -0.007025 -0.00405588564 -0.0005 0 -0.00811177128 -0.0005"/>
    <mesh name="chamfer5" vertex="0 -0.00580237021 -0.0005 0.005025 -0.0029011851 -0.0005 0 -0.00811177128 -0.0005 0.007025 -0.00405588564 -0.0005 0 -0.00637972047 0 0.005525 -0.00318986024 0 0 -0.00811177128 0 0.007025 -0.00405588564 0"/>
    <mesh name="wall5" vertex="0 -0.00580237021 -0.01 0.005025 -0.0029011851 -0.01 0 -0.00811177128 -0.01 0.007025 -0.00405588564 -0.01 0 -0.00580237021 -0.0005 0.005025 -0.0029011851 -0.0005 0 -0.00811177128 -0.0005 0.007025 -0.00405588564 -0.0005"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0.1 0.1 0.01"/>
    <body name="fixture" pos="0 0 0.012">
      <site name="mating" pos="0 0 0"/>
      <geom name="chamfer0" type="mesh" mesh="chamfer0"/>
      <geom name="wall0" type="mesh" mesh="wall0"/>
      <geom name="chamfer1" type="mesh" mesh="chamfer1"/>
      <geom name="wall1" type="mesh" mesh="wall1"/>
      <geom name="chamfer2" type="mesh" mesh="chamfer2"/>
      <geom name="wall2" type="mesh" mesh="wall2"/>
      <geom name="chamfer3" type="mesh" mesh="chamfer3"/>
      <geom name="wall3" type="mesh" mesh="wall3"/>
      <geom name="chamfer4" type="mesh" mesh="chamfer4"/>
      <geom name="wall4" type="mesh" mesh="wall4"/>
      <geom name="chamfer5" type="mesh" mesh="chamfer5"/>
      <geom name="wall5" type="mesh" mesh="wall5"/>
      <geom name="floor_plate" type="cylinder" size="0.00811177128 0.001" pos="0 0 -0.011"/>
    </body>
    <body name="plug" pos="0 0 0.017">
      <freejoint/>
      <geom name="shaft" type="mesh" mesh="hex_prism"/>
      <geom name="marker" type="sphere" size="0.001" pos="0.005 0 0.018" contype="0" conaffinity="0" density="0" rgba="1 0 0 1"/>
      <site name="tip" pos="0 0 0"/>
    </body>
  </worldbody>
</mujoco>
