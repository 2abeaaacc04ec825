<?xml version="1.0"?>
<!-- A six-axis arm with the published kinematics of a Universal Robots UR5 (the DH table of
     its data sheet: d1 = 0.089159, a2 = 0.425, a3 = 0.39225, d4 = 0.10915, d5 = 0.09465,
     d6 = 0.0823 m), laid out joint by joint as the ROS-Industrial description does. Joint
     limits are the "limited" variant's +-pi, which keeps every joint within one turn.
     Collision bodies are primitives sized from the arm's drawings: one cylinder per link,
     slightly inside the real housings so links two apart do not touch when folded.
     At q = 0 the arm is stretched out horizontally along +x. -->
<robot name="six_axis">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>

  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.040"/>
      <geometry><cylinder radius="0.075" length="0.080"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="150" velocity="3.15"/>
  </joint>

  <link name="shoulder_link">
    <collision>
      <origin xyz="0 0.02 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.060" length="0.120"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="150" velocity="3.15"/>
  </joint>

  <link name="upper_arm_link">
    <collision>
      <origin xyz="0 0 0.2125"/>
      <geometry><cylinder radius="0.054" length="0.300"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="150" velocity="3.15"/>
  </joint>

  <link name="forearm_link">
    <collision>
      <origin xyz="0 0 0.196"/>
      <geometry><cylinder radius="0.045" length="0.280"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="28" velocity="3.2"/>
  </joint>

  <link name="wrist_1_link">
    <collision>
      <origin xyz="0 0.093 0"/>
      <geometry><cylinder radius="0.040" length="0.070"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.093 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="28" velocity="3.2"/>
  </joint>

  <link name="wrist_2_link">
    <collision>
      <origin xyz="0 0 0.09465" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.040" length="0.070"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="28" velocity="3.2"/>
  </joint>

  <link name="wrist_3_link">
    <collision>
      <origin xyz="0 0.0723 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.020"/></geometry>
    </collision>
  </link>

  <joint name="tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
  </joint>

  <link name="tool0"/>
</robot>
