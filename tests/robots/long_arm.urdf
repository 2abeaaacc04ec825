<?xml version="1.0"?>
<!-- A second planar 3R arm for tests, made from the Hand/Eye description: other link lengths
     (250 and 160 mm), other limits, other link and joint names; the same c-bracket. Nothing in
     the framework or the plugins knows it: it is set up through tests/config/long_arm.yaml. -->
<robot name="long_arm">
  <material name="aluminium"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="bracket"><color rgba="0.25 0.25 0.28 1"/></material>

  <link name="root">
    <visual>
      <origin xyz="-0.030 0 0.28325"/>
      <geometry><box size="0.083 0.032 0.5665"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision name="mast">
      <origin xyz="-0.030 0 0.28325"/>
      <geometry><box size="0.083 0.032 0.5665"/></geometry>
    </collision>
  </link>

  <joint name="j_base" type="revolute">
    <parent link="root"/>
    <child link="link_a"/>
    <origin xyz="0 0 0.024"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="1.5" velocity="5.0"/>
  </joint>

  <link name="link_a">
    <visual>
      <origin xyz="0.126 0 0"/>
      <geometry><box size="0.252 0.040 0.048"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0.126 0 0"/>
      <geometry><box size="0.252 0.040 0.048"/></geometry>
    </collision>
  </link>

  <joint name="j_mid" type="revolute">
    <parent link="link_a"/>
    <child link="link_b"/>
    <origin xyz="0.250 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.4" upper="2.4" effort="1.5" velocity="5.0"/>
  </joint>

  <link name="link_b">
    <visual>
      <origin xyz="0.081 0 0"/>
      <geometry><box size="0.162 0.040 0.048"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0.081 0 0"/>
      <geometry><box size="0.162 0.040 0.048"/></geometry>
    </collision>
  </link>

  <joint name="j_tip" type="revolute">
    <parent link="link_b"/>
    <child link="link_c"/>
    <origin xyz="0.160 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.3" upper="2.3" effort="1.5" velocity="5.0"/>
  </joint>

  <!-- The open c-bracket: palm, back plate and two fingers; its opening faces +x. -->
  <link name="link_c">
    <visual>
      <origin xyz="0.0265 0 0"/>
      <geometry><box size="0.053 0.030 0.048"/></geometry>
      <material name="bracket"/>
    </visual>
    <collision name="palm">
      <origin xyz="0.0265 0 0"/>
      <geometry><box size="0.053 0.030 0.048"/></geometry>
    </collision>
    <collision name="back_plate">
      <origin xyz="0.0565 0 0"/>
      <geometry><box size="0.007 0.050 0.048"/></geometry>
    </collision>
    <collision name="finger_left">
      <origin xyz="0.0775 0.0225 0"/>
      <geometry><box size="0.035 0.0025 0.048"/></geometry>
    </collision>
    <collision name="finger_right">
      <origin xyz="0.0775 -0.0225 0"/>
      <geometry><box size="0.035 0.0025 0.048"/></geometry>
    </collision>
  </link>

  <!-- The point a pushed object is held at: the c-bracket centre, 8 mm below the wrist plane. -->
  <joint name="tool_fixed" type="fixed">
    <parent link="link_c"/>
    <child link="tool_point"/>
    <origin xyz="0.0797 0 -0.008"/>
  </joint>
  <link name="tool_point"/>
</robot>
