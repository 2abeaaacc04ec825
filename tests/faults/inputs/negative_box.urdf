<?xml version="1.0"?>
<!-- The Tekkotsu Hand/Eye planar arm (its data sheet: docs/architecture.md), in metres and radians.
     All joints turn about z; the arm moves in the plane 24 mm above the base frame. Collision
     boxes span z = 0 .. 48 mm in the base frame, so pieces on the table meet them. -->
<robot name="handeye">
  <material name="aluminium"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="bracket"><color rgba="0.25 0.25 0.28 1"/></material>

  <link name="base">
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

  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.024"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.18166" upper="2.18166" effort="1.5" velocity="5.0"/>
  </joint>

  <link name="upper_arm">
    <visual>
      <origin xyz="0.1095 0 0"/>
      <geometry><box size="0.219 0.040 0.048"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0.1095 0 0"/>
      <geometry><box size="0.1 -0.02 0.03"/></geometry>
    </collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.217 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.61799" upper="2.61799" effort="1.5" velocity="5.0"/>
  </joint>

  <link name="forearm">
    <visual>
      <origin xyz="0.094 0 0"/>
      <geometry><box size="0.188 0.040 0.048"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0.094 0 0"/>
      <geometry><box size="0.188 0.040 0.048"/></geometry>
    </collision>
  </link>

  <joint name="wrist" type="revolute">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0.186 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.61799" upper="2.61799" effort="1.5" velocity="5.0"/>
  </joint>

  <!-- The open c-bracket: palm, back plate and two fingers; its opening faces +x. -->
  <link name="hand">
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
  <joint name="gripper_fixed" type="fixed">
    <parent link="hand"/>
    <child link="gripper"/>
    <origin xyz="0.0797 0 -0.008"/>
  </joint>
  <link name="gripper"/>
</robot>
