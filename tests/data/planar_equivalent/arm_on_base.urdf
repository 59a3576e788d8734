<?xml version="1.0"?>
<!-- planar/mobile_arm.urdf without its planar joint: its root link base_link, which --planar-base
     puts on the floor as the planar joint does: eomgen's own test model. -->
<robot name="mobile_arm">
  <link name="base_link">
    <inertial>
      <origin xyz="0.05 0.01 0.12" rpy="0 0 0"/>
      <mass value="20.0"/>
      <inertia ixx="0.52" ixy="0.01" ixz="-0.02" iyy="0.61" iyz="0.015" izz="0.83"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0.2 0.0 0.3" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.01 -0.02 0.11" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="0.021" ixy="0.001" ixz="0.002" iyy="0.019" iyz="-0.0015" izz="0.008"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0.03 0.25" rpy="0.1 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.15 0.005 -0.01" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0.0003" ixz="-0.0002" iyy="0.011" iyz="0.0001" izz="0.0105"/>
    </inertial>
  </link>
</robot>
