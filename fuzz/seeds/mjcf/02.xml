<mujoco model="hopper">
  <asset><mesh name="shell" file="missing.stl"/></asset>
  <worldbody>
    <body name="torso" pos="0 0 1">
      <freejoint/>
      <inertial mass="4" pos="0 0 0" diaginertia="0.1 0.2 0.3"/>
      <geom type="mesh" mesh="shell"/>
      <body name="leg" pos="0 0 -0.2">
        <joint name="hip" type="hinge" axis="0 1 0" range="-60 60"/>
        <joint name="knee" type="slide" axis="0 0 1"/>
        <geom type="box" size="0.02 0.02 0.2" pos="0 0 -0.2" density="1000"/>
        <site name="foot" pos="0 0 -0.4"/>
      </body>
    </body>
  </worldbody>
  <tendon><fixed name="t"><joint joint="hip" coef="1"/></fixed></tendon>
</mujoco>
