<mujoco model="arm">
  <compiler angle="radian" autolimits="true"/>
  <option integrator="implicitfast" gravity="0 0 -9.81"/>
  <default>
    <joint axis="0 1 0" damping="0.5" armature="0.01"/>
    <default class="small"><joint range="-1 1" frictionloss="0.1"/><motor forcerange="-5 5"/></default>
  </default>
  <worldbody>
    <body name="upper" pos="0 0 0.5" euler="0 0.3 0">
      <joint name="shoulder" pos="0 0 0.05"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.03" mass="1"/>
      <body name="lower" pos="0.4 0 0" childclass="small">
        <joint name="elbow"/>
        <joint name="roll" axis="1 0 0" ref="0.2"/>
        <inertial mass="0.5" pos="0.15 0 0" fullinertia="0.01 0.02 0.02 0.001 0 0"/>
        <site name="tool" pos="0.3 0 0" quat="0.7071068 0 0.7071068 0"/>
      </body>
    </body>
  </worldbody>
  <equality><joint joint1="roll" joint2="elbow" polycoef="0 0.5 0 0 0"/></equality>
  <actuator><motor joint="shoulder" gear="2" forcerange="-10 10"/><motor class="small" joint="elbow"/></actuator>
</mujoco>
