<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <body name="plug">
      <site name="tip"/>
      <geom type="box" size="0.01 0.01 0.01" pos="0 0 0.01"/>
      <body name="inner"><geom type="sphere" size="0.002" pos="0 0 0.02"/></body>
    </body>
    <body name="fixture">
      <site name="mating"/>
      <geom type="box" size="0.01 0.01 0.01" pos="0 0 -0.01"/>
      <geom type="cylinder" size="0.005 0.01" pos="0.02 0 -0.01" quat="1 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
