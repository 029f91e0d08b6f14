<?xml version="1.0"?>
<!-- The bundled robot: a UR10 arm built from primitive shapes, with the published UR10 DH
     kinematics (d1 0.1273, a2 -0.612, a3 -0.5723, d4 0.163941, d5 0.1157, d6 0.0922), and a
     two-finger gripper. Each joint origin is Tx(a[i-1]) Rx(alpha[i-1]) Tz(d[i]) of the DH table,
     so wrist_3_link is the DH flange frame. The tool frame `tcp` follows the kitchen's gripper
     convention (core/sim/scene.h GripperSpec): z is the approach axis, the fingers open along x,
     and the tool point is between the fingers, halfway along them (palm 0.04 + finger 0.10 / 2). -->
<robot name="ur10">
  <material name="ur_blue"><color rgba="0.35 0.55 0.75 1"/></material>
  <material name="ur_grey"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.22 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.09" length="0.08"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>
  <link name="shoulder_link">
    <visual>
      <origin xyz="0 0 -0.04"/>
      <geometry><cylinder radius="0.075" length="0.10"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <visual>
      <origin xyz="0 -0.03 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.075" length="0.18"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>
  <link name="upper_arm_link">
    <visual>
      <origin xyz="-0.306 0 0.06" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.06" length="0.612"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <visual>
      <origin xyz="-0.612 0 0.03"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>
  <link name="forearm_link">
    <visual>
      <origin xyz="-0.286 0 0.0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.045" length="0.5723"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>
  <link name="wrist_1_link">
    <visual>
      <origin xyz="0 0 -0.02"/>
      <geometry><cylinder radius="0.045" length="0.11"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>
  <link name="wrist_2_link">
    <visual>
      <origin xyz="0 0 -0.02"/>
      <geometry><cylinder radius="0.045" length="0.10"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>
  <link name="wrist_3_link">
    <visual>
      <origin xyz="0 0 -0.02"/>
      <geometry><cylinder radius="0.0315" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <link name="gripper_palm">
    <visual>
      <origin xyz="0 0 0.02"/>
      <geometry><box size="0.14 0.04 0.04"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <link name="left_finger">
    <visual>
      <geometry><box size="0.015 0.03 0.10"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>
  <link name="right_finger">
    <visual>
      <geometry><box size="0.015 0.03 0.10"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>
  <link name="tcp"/>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1273" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="330" velocity="2.16"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="330" velocity="2.16"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.612 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415927" upper="3.1415927" effort="150" velocity="3.15"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.5723 0 0.163941" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="54" velocity="3.2"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 -0.1157 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="54" velocity="3.2"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0.0922 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="54" velocity="3.2"/>
  </joint>
  <joint name="gripper_mount" type="fixed">
    <parent link="wrist_3_link"/><child link="gripper_palm"/>
  </joint>
  <!-- Finger value 0 = closed (inner faces touch), 0.05 = open (0.10 apart). -->
  <joint name="left_finger_joint" type="prismatic">
    <parent link="gripper_palm"/><child link="left_finger"/>
    <origin xyz="0.0075 0 0.09"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.05" effort="40" velocity="0.1"/>
  </joint>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="gripper_palm"/><child link="right_finger"/>
    <origin xyz="-0.0075 0 0.09"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.05" effort="40" velocity="0.1"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_palm"/><child link="tcp"/>
    <origin xyz="0 0 0.09"/>
  </joint>
</robot>
