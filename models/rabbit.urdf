<?xml version="1.0"?>
<!-- RABBIT five-link planar biped (Westervelt, Grizzle et al., "Feedback Control of Dynamic Bipedal
     Robot Locomotion", 2007; parameters as in FROST five_link_walker.urdf).
     Read by include/minnorm/io/urdf.hpp, which accepts only the subset used here.
     Conventions: every joint rotates about +y (axis 0 1 0); at joint angle 0 every link points along
     its parent's +z, so URDF joint angles are exactly the model's q1, q2 (q1 = pi: leg straight down).
     The torso is the floating base of the plane (x, z, theta_T are not URDF joints). Each link's frame
     is at its proximal joint; its COM (inertial origin) lies on +z. iyy is the planar inertia about the
     COM; ixx = izz are nonzero placeholders (same value) for simulators that need a full inertia.
     The toes are collision spheres, r = 0.015 m, centred at the tibia ends. The model's contact point
     is the tibia end itself. Gear ratio and rotor inertia: <transmission>, one per actuated joint;
     <rotorInertia> (kg m^2, about the motor axis) is our extension of the ROS transmission format. -->
<robot name="rabbit">
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="1.33" ixy="0" ixz="0" iyy="1.33" iyz="0" izz="1.33"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.625"/></geometry>
    </visual>
  </link>

  <link name="femur_right">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="6.8"/>
      <inertia ixx="0.47" ixy="0" ixz="0" iyy="0.47" iyz="0" izz="0.47"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.4"/></geometry>
    </visual>
  </link>
  <link name="tibia_right">
    <inertial>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.20" ixy="0" ixz="0" iyy="0.20" iyz="0" izz="0.20"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.4"/></geometry>
    </visual>
    <collision name="toe_right">
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>

  <link name="femur_left">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="6.8"/>
      <inertia ixx="0.47" ixy="0" ixz="0" iyy="0.47" iyz="0" izz="0.47"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.4"/></geometry>
    </visual>
  </link>
  <link name="tibia_left">
    <inertial>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.20" ixy="0" ixz="0" iyy="0.20" iyz="0" izz="0.20"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.4"/></geometry>
    </visual>
    <collision name="toe_left">
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>

  <!-- Joint limits: torque bound 150 N m (public code; not from a primary source). -->
  <joint name="q1_right" type="revolute">
    <parent link="torso"/>
    <child link="femur_right"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="150" velocity="100"/>
  </joint>
  <joint name="q2_right" type="revolute">
    <parent link="femur_right"/>
    <child link="tibia_right"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="150" velocity="100"/>
  </joint>
  <joint name="q1_left" type="revolute">
    <parent link="torso"/>
    <child link="femur_left"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="150" velocity="100"/>
  </joint>
  <joint name="q2_left" type="revolute">
    <parent link="femur_left"/>
    <child link="tibia_left"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="150" velocity="100"/>
  </joint>

  <transmission name="t_q1_right">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="q1_right"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m_q1_right"><mechanicalReduction>50</mechanicalReduction><rotorInertia>3.32e-4</rotorInertia></actuator>
  </transmission>
  <transmission name="t_q2_right">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="q2_right"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m_q2_right"><mechanicalReduction>50</mechanicalReduction><rotorInertia>3.32e-4</rotorInertia></actuator>
  </transmission>
  <transmission name="t_q1_left">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="q1_left"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m_q1_left"><mechanicalReduction>50</mechanicalReduction><rotorInertia>3.32e-4</rotorInertia></actuator>
  </transmission>
  <transmission name="t_q2_left">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="q2_left"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m_q2_left"><mechanicalReduction>50</mechanicalReduction><rotorInertia>3.32e-4</rotorInertia></actuator>
  </transmission>
</robot>
