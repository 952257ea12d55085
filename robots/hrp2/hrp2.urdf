<?xml version='1.0' encoding='UTF-8'?>
<!-- Generated from model.yaml by `stepover robot build robots/hrp2/`; do not edit: change model.yaml and rebuild. -->
<robot name="hrp2">
  <link name="WAIST">
    <inertial>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0"/>
      <mass value="6.5"/>
      <inertia ixx="0.045770833333" ixy="0.0" ixz="0.0" iyy="0.030820833333" iyz="0.0" izz="0.058283333333"/>
    </inertial>
    <visual name="WAIST_0">
      <geometry>
        <box size="0.2 0.26 0.13"/>
      </geometry>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="WAIST_0">
      <geometry>
        <box size="0.2 0.26 0.13"/>
      </geometry>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RLEG_LINK0">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="1.0"/>
      <inertia ixx="0.000883333333" ixy="0.0" ixz="0.0" iyy="0.001041666667" iyz="0.0" izz="0.001508333333"/>
    </inertial>
    <visual name="RLEG_LINK0_0">
      <geometry>
        <box size="0.1 0.09 0.05"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="RLEG_LINK0_0">
      <geometry>
        <box size="0.1 0.09 0.05"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RLEG_LINK1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0015" ixy="0.0" ixz="0.0" iyy="0.00244" iyz="0.0" izz="0.00244"/>
    </inertial>
    <visual name="RLEG_LINK1_0">
      <geometry>
        <cylinder radius="0.05" length="0.13"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="RLEG_LINK1_0">
      <geometry>
        <cylinder radius="0.05" length="0.13"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="RLEG_LINK2">
    <inertial>
      <origin xyz="0.0 0.0 -0.15" rpy="0.0 -0.0 0.0"/>
      <mass value="3.9"/>
      <inertia ixx="0.0226525" ixy="0.0" ixz="0.0" iyy="0.0242125" iyz="0.0" izz="0.009425"/>
    </inertial>
    <visual name="RLEG_LINK2_0">
      <geometry>
        <box size="0.13 0.11 0.24"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.15" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="RLEG_LINK2_0">
      <geometry>
        <box size="0.13 0.11 0.24"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.15" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RLEG_LINK3">
    <inertial>
      <origin xyz="0.030179656204 0.0 -0.107903744641" rpy="0.0 -0.0 0.0"/>
      <mass value="1.8"/>
      <inertia ixx="0.019653464275" ixy="0.0" ixz="-0.003682349743" iyy="0.02129269026" iyz="0.0" izz="0.004515146306"/>
    </inertial>
    <visual name="RLEG_LINK3_0">
      <geometry>
        <mesh filename="meshes/shank_knee.obj"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <visual name="RLEG_LINK3_1">
      <geometry>
        <mesh filename="meshes/shank_shin.obj"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <visual name="RLEG_LINK3_2">
      <geometry>
        <box size="0.08 0.08 0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.26" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="RLEG_LINK3_0">
      <geometry>
        <mesh filename="meshes/shank_knee.obj"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision name="RLEG_LINK3_1">
      <geometry>
        <mesh filename="meshes/shank_shin.obj"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision name="RLEG_LINK3_2">
      <geometry>
        <box size="0.08 0.08 0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.26" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RLEG_LINK4">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000251875" ixy="0.0" ixz="0.0" iyy="0.00018375" iyz="0.0" izz="0.000251875"/>
    </inertial>
    <visual name="RLEG_LINK4_0">
      <geometry>
        <cylinder radius="0.035" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="RLEG_LINK4_0">
      <geometry>
        <cylinder radius="0.035" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RLEG_LINK5">
    <inertial>
      <origin xyz="0.02 0.0 -0.07" rpy="0.0 -0.0 0.0"/>
      <mass value="1.3"/>
      <inertia ixx="0.002654166667" ixy="0.0" ixz="0.0" iyy="0.006770833333" iyz="0.0" izz="0.008363333333"/>
    </inertial>
    <visual name="RLEG_LINK5_0">
      <geometry>
        <box size="0.24 0.14 0.07"/>
      </geometry>
      <origin xyz="0.02 0.0 -0.07" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="RLEG_LINK5_0">
      <geometry>
        <box size="0.24 0.14 0.07"/>
      </geometry>
      <origin xyz="0.02 0.0 -0.07" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RLEG_SOLE">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="LLEG_LINK0">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="1.0"/>
      <inertia ixx="0.000883333333" ixy="0.0" ixz="0.0" iyy="0.001041666667" iyz="0.0" izz="0.001508333333"/>
    </inertial>
    <visual name="LLEG_LINK0_0">
      <geometry>
        <box size="0.1 0.09 0.05"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="LLEG_LINK0_0">
      <geometry>
        <box size="0.1 0.09 0.05"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LLEG_LINK1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0015" ixy="0.0" ixz="0.0" iyy="0.00244" iyz="0.0" izz="0.00244"/>
    </inertial>
    <visual name="LLEG_LINK1_0">
      <geometry>
        <cylinder radius="0.05" length="0.13"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="LLEG_LINK1_0">
      <geometry>
        <cylinder radius="0.05" length="0.13"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="LLEG_LINK2">
    <inertial>
      <origin xyz="0.0 0.0 -0.15" rpy="0.0 -0.0 0.0"/>
      <mass value="3.9"/>
      <inertia ixx="0.0226525" ixy="0.0" ixz="0.0" iyy="0.0242125" iyz="0.0" izz="0.009425"/>
    </inertial>
    <visual name="LLEG_LINK2_0">
      <geometry>
        <box size="0.13 0.11 0.24"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.15" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="LLEG_LINK2_0">
      <geometry>
        <box size="0.13 0.11 0.24"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.15" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LLEG_LINK3">
    <inertial>
      <origin xyz="0.030179656204 0.0 -0.107903744641" rpy="0.0 -0.0 0.0"/>
      <mass value="1.8"/>
      <inertia ixx="0.019653464275" ixy="0.0" ixz="-0.003682349743" iyy="0.02129269026" iyz="0.0" izz="0.004515146306"/>
    </inertial>
    <visual name="LLEG_LINK3_0">
      <geometry>
        <mesh filename="meshes/shank_knee.obj"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <visual name="LLEG_LINK3_1">
      <geometry>
        <mesh filename="meshes/shank_shin.obj"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <visual name="LLEG_LINK3_2">
      <geometry>
        <box size="0.08 0.08 0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.26" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="LLEG_LINK3_0">
      <geometry>
        <mesh filename="meshes/shank_knee.obj"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision name="LLEG_LINK3_1">
      <geometry>
        <mesh filename="meshes/shank_shin.obj"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision name="LLEG_LINK3_2">
      <geometry>
        <box size="0.08 0.08 0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.26" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LLEG_LINK4">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000251875" ixy="0.0" ixz="0.0" iyy="0.00018375" iyz="0.0" izz="0.000251875"/>
    </inertial>
    <visual name="LLEG_LINK4_0">
      <geometry>
        <cylinder radius="0.035" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="LLEG_LINK4_0">
      <geometry>
        <cylinder radius="0.035" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LLEG_LINK5">
    <inertial>
      <origin xyz="0.02 0.0 -0.07" rpy="0.0 -0.0 0.0"/>
      <mass value="1.3"/>
      <inertia ixx="0.002654166667" ixy="0.0" ixz="0.0" iyy="0.006770833333" iyz="0.0" izz="0.008363333333"/>
    </inertial>
    <visual name="LLEG_LINK5_0">
      <geometry>
        <box size="0.24 0.14 0.07"/>
      </geometry>
      <origin xyz="0.02 0.0 -0.07" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="LLEG_LINK5_0">
      <geometry>
        <box size="0.24 0.14 0.07"/>
      </geometry>
      <origin xyz="0.02 0.0 -0.07" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LLEG_SOLE">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <link name="CHEST_LINK0">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000915" ixy="0.0" ixz="0.0" iyy="0.000915" iyz="0.0" izz="0.00147"/>
    </inertial>
    <visual name="CHEST_LINK0_0">
      <geometry>
        <cylinder radius="0.07" length="0.06"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="CHEST_LINK0_0">
      <geometry>
        <cylinder radius="0.07" length="0.06"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="CHEST_LINK1">
    <inertial>
      <origin xyz="-0.005 0.0 0.29" rpy="0.0 -0.0 0.0"/>
      <mass value="20.0"/>
      <inertia ixx="0.502666666667" ixy="0.0" ixz="0.0" iyy="0.420673333333" iyz="0.0" izz="0.218006666667"/>
    </inertial>
    <visual name="CHEST_LINK1_0">
      <geometry>
        <box size="0.202 0.3 0.46"/>
      </geometry>
      <origin xyz="-0.005 0.0 0.29" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="CHEST_LINK1_0">
      <geometry>
        <box size="0.202 0.3 0.46"/>
      </geometry>
      <origin xyz="-0.005 0.0 0.29" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="HEAD_LINK0">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000213333333" ixy="0.0" ixz="0.0" iyy="0.000213333333" iyz="0.0" izz="0.00032"/>
    </inertial>
    <visual name="HEAD_LINK0_0">
      <geometry>
        <cylinder radius="0.04" length="0.04"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="HEAD_LINK0_0">
      <geometry>
        <cylinder radius="0.04" length="0.04"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="HEAD_LINK1">
    <inertial>
      <origin xyz="0.01 0.0 0.135" rpy="0.0 -0.0 0.0"/>
      <mass value="2.3"/>
      <inertia ixx="0.013876666667" ixy="0.0" ixz="0.0" iyy="0.015333333333" iyz="0.0" izz="0.013876666667"/>
    </inertial>
    <visual name="HEAD_LINK1_0">
      <geometry>
        <box size="0.2 0.18 0.2"/>
      </geometry>
      <origin xyz="0.01 0.0 0.135" rpy="0.0 -0.0 0.0"/>
      <material name="head">
        <color rgba="0.2 0.2 0.22 1.0"/>
      </material>
    </visual>
    <collision name="HEAD_LINK1_0">
      <geometry>
        <box size="0.2 0.18 0.2"/>
      </geometry>
      <origin xyz="0.01 0.0 0.135" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RARM_LINK0">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000926666667" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.000926666667"/>
    </inertial>
    <visual name="RARM_LINK0_0">
      <geometry>
        <cylinder radius="0.05" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="RARM_LINK0_0">
      <geometry>
        <cylinder radius="0.05" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RARM_LINK1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006075" ixy="0.0" ixz="0.0" iyy="0.00070875" iyz="0.0" izz="0.00070875"/>
    </inertial>
    <visual name="RARM_LINK1_0">
      <geometry>
        <cylinder radius="0.045" length="0.09"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="RARM_LINK1_0">
      <geometry>
        <cylinder radius="0.045" length="0.09"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="RARM_LINK2">
    <inertial>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
      <mass value="1.3"/>
      <inertia ixx="0.004568958333" ixy="0.0" ixz="0.0" iyy="0.004568958333" iyz="0.0" izz="0.00131625"/>
    </inertial>
    <visual name="RARM_LINK2_0">
      <geometry>
        <cylinder radius="0.045" length="0.19"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="RARM_LINK2_0">
      <geometry>
        <cylinder radius="0.045" length="0.19"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RARM_LINK3">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000466666667" ixy="0.0" ixz="0.0" iyy="0.0004" iyz="0.0" izz="0.000466666667"/>
    </inertial>
    <visual name="RARM_LINK3_0">
      <geometry>
        <cylinder radius="0.04" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="RARM_LINK3_0">
      <geometry>
        <cylinder radius="0.04" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RARM_LINK4">
    <inertial>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002726666667" ixy="0.0" ixz="0.0" iyy="0.002726666667" iyz="0.0" izz="0.00064"/>
    </inertial>
    <visual name="RARM_LINK4_0">
      <geometry>
        <cylinder radius="0.04" length="0.19"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="RARM_LINK4_0">
      <geometry>
        <cylinder radius="0.04" length="0.19"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RARM_LINK5">
    <inertial>
      <origin xyz="0.0 0.0 -0.035" rpy="0.0 -0.0 0.0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000353333333" ixy="0.0" ixz="0.0" iyy="0.000433333333" iyz="0.0" izz="0.000246666667"/>
    </inertial>
    <visual name="RARM_LINK5_0">
      <geometry>
        <box size="0.07 0.05 0.09"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.035" rpy="0.0 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="RARM_LINK5_0">
      <geometry>
        <box size="0.07 0.05 0.09"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.035" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="RARM_LINK6">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0.0 -0.0 0.0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000133333333" ixy="0.0" ixz="0.0" iyy="0.000133333333" iyz="0.0" izz="5.3333333e-05"/>
    </inertial>
    <visual name="RARM_LINK6_0">
      <geometry>
        <box size="0.04 0.04 0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.04" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="RARM_LINK6_0">
      <geometry>
        <box size="0.04 0.04 0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.04" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LARM_LINK0">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000926666667" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.000926666667"/>
    </inertial>
    <visual name="LARM_LINK0_0">
      <geometry>
        <cylinder radius="0.05" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="LARM_LINK0_0">
      <geometry>
        <cylinder radius="0.05" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LARM_LINK1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006075" ixy="0.0" ixz="0.0" iyy="0.00070875" iyz="0.0" izz="0.00070875"/>
    </inertial>
    <visual name="LARM_LINK1_0">
      <geometry>
        <cylinder radius="0.045" length="0.09"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="LARM_LINK1_0">
      <geometry>
        <cylinder radius="0.045" length="0.09"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="LARM_LINK2">
    <inertial>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
      <mass value="1.3"/>
      <inertia ixx="0.004568958333" ixy="0.0" ixz="0.0" iyy="0.004568958333" iyz="0.0" izz="0.00131625"/>
    </inertial>
    <visual name="LARM_LINK2_0">
      <geometry>
        <cylinder radius="0.045" length="0.19"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="LARM_LINK2_0">
      <geometry>
        <cylinder radius="0.045" length="0.19"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LARM_LINK3">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000466666667" ixy="0.0" ixz="0.0" iyy="0.0004" iyz="0.0" izz="0.000466666667"/>
    </inertial>
    <visual name="LARM_LINK3_0">
      <geometry>
        <cylinder radius="0.04" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="LARM_LINK3_0">
      <geometry>
        <cylinder radius="0.04" length="0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LARM_LINK4">
    <inertial>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002726666667" ixy="0.0" ixz="0.0" iyy="0.002726666667" iyz="0.0" izz="0.00064"/>
    </inertial>
    <visual name="LARM_LINK4_0">
      <geometry>
        <cylinder radius="0.04" length="0.19"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="LARM_LINK4_0">
      <geometry>
        <cylinder radius="0.04" length="0.19"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.125" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LARM_LINK5">
    <inertial>
      <origin xyz="0.0 0.0 -0.035" rpy="0.0 -0.0 0.0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000353333333" ixy="0.0" ixz="0.0" iyy="0.000433333333" iyz="0.0" izz="0.000246666667"/>
    </inertial>
    <visual name="LARM_LINK5_0">
      <geometry>
        <box size="0.07 0.05 0.09"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.035" rpy="0.0 -0.0 0.0"/>
      <material name="joint">
        <color rgba="0.25 0.35 0.6 1.0"/>
      </material>
    </visual>
    <collision name="LARM_LINK5_0">
      <geometry>
        <box size="0.07 0.05 0.09"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.035" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="LARM_LINK6">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0.0 -0.0 0.0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000133333333" ixy="0.0" ixz="0.0" iyy="0.000133333333" iyz="0.0" izz="5.3333333e-05"/>
    </inertial>
    <visual name="LARM_LINK6_0">
      <geometry>
        <box size="0.04 0.04 0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.04" rpy="0.0 -0.0 0.0"/>
      <material name="body">
        <color rgba="0.82 0.83 0.86 1.0"/>
      </material>
    </visual>
    <collision name="LARM_LINK6_0">
      <geometry>
        <box size="0.04 0.04 0.08"/>
      </geometry>
      <origin xyz="0.0 0.0 -0.04" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <joint name="RLEG_JOINT0" type="revolute">
    <parent link="WAIST"/>
    <child link="RLEG_LINK0"/>
    <origin xyz="0.0 -0.095 -0.015" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="120.0" velocity="4.0" lower="-0.8726646259971648" upper="0.8726646259971648"/>
  </joint>
  <joint name="RLEG_JOINT1" type="revolute">
    <parent link="RLEG_LINK0"/>
    <child link="RLEG_LINK1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="200.0" velocity="4.0" lower="-0.6108652381980153" upper="0.4363323129985824"/>
  </joint>
  <joint name="RLEG_JOINT2" type="revolute">
    <parent link="RLEG_LINK1"/>
    <child link="RLEG_LINK2"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="250.0" velocity="4.0" lower="-2.181661564992912" upper="0.7330382858376184"/>
  </joint>
  <joint name="RLEG_JOINT3" type="revolute">
    <parent link="RLEG_LINK2"/>
    <child link="RLEG_LINK3"/>
    <origin xyz="0.0 0.0 -0.3" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="300.0" velocity="4.5" lower="0.0" upper="2.6179938779914944"/>
  </joint>
  <joint name="RLEG_JOINT4" type="revolute">
    <parent link="RLEG_LINK3"/>
    <child link="RLEG_LINK4"/>
    <origin xyz="0.0 0.0 -0.3" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="200.0" velocity="4.0" lower="-1.3089969389957472" upper="0.7330382858376184"/>
  </joint>
  <joint name="RLEG_JOINT5" type="revolute">
    <parent link="RLEG_LINK4"/>
    <child link="RLEG_LINK5"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="150.0" velocity="4.0" lower="-0.5235987755982988" upper="0.5235987755982988"/>
  </joint>
  <joint name="RLEG_SOLE_JOINT" type="fixed">
    <parent link="RLEG_LINK5"/>
    <child link="RLEG_SOLE"/>
    <origin xyz="0.0 0.0 -0.105" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="LLEG_JOINT0" type="revolute">
    <parent link="WAIST"/>
    <child link="LLEG_LINK0"/>
    <origin xyz="0.0 0.095 -0.015" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="120.0" velocity="4.0" lower="-0.8726646259971648" upper="0.8726646259971648"/>
  </joint>
  <joint name="LLEG_JOINT1" type="revolute">
    <parent link="LLEG_LINK0"/>
    <child link="LLEG_LINK1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="200.0" velocity="4.0" lower="-0.4363323129985824" upper="0.6108652381980153"/>
  </joint>
  <joint name="LLEG_JOINT2" type="revolute">
    <parent link="LLEG_LINK1"/>
    <child link="LLEG_LINK2"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="250.0" velocity="4.0" lower="-2.181661564992912" upper="0.7330382858376184"/>
  </joint>
  <joint name="LLEG_JOINT3" type="revolute">
    <parent link="LLEG_LINK2"/>
    <child link="LLEG_LINK3"/>
    <origin xyz="0.0 0.0 -0.3" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="300.0" velocity="4.5" lower="0.0" upper="2.6179938779914944"/>
  </joint>
  <joint name="LLEG_JOINT4" type="revolute">
    <parent link="LLEG_LINK3"/>
    <child link="LLEG_LINK4"/>
    <origin xyz="0.0 0.0 -0.3" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="200.0" velocity="4.0" lower="-1.3089969389957472" upper="0.7330382858376184"/>
  </joint>
  <joint name="LLEG_JOINT5" type="revolute">
    <parent link="LLEG_LINK4"/>
    <child link="LLEG_LINK5"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="150.0" velocity="4.0" lower="-0.5235987755982988" upper="0.5235987755982988"/>
  </joint>
  <joint name="LLEG_SOLE_JOINT" type="fixed">
    <parent link="LLEG_LINK5"/>
    <child link="LLEG_SOLE"/>
    <origin xyz="0.0 0.0 -0.105" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="CHEST_JOINT0" type="revolute">
    <parent link="WAIST"/>
    <child link="CHEST_LINK0"/>
    <origin xyz="0.0 0.0 0.1" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="150.0" velocity="3.0" lower="-0.7853981633974483" upper="0.7853981633974483"/>
  </joint>
  <joint name="CHEST_JOINT1" type="revolute">
    <parent link="CHEST_LINK0"/>
    <child link="CHEST_LINK1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="250.0" velocity="3.0" lower="-0.17453292519943295" upper="0.7853981633974483"/>
  </joint>
  <joint name="HEAD_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="HEAD_LINK0"/>
    <origin xyz="0.0 0.0 0.54" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="10.0" velocity="5.0" lower="-0.7853981633974483" upper="0.7853981633974483"/>
  </joint>
  <joint name="HEAD_JOINT1" type="revolute">
    <parent link="HEAD_LINK0"/>
    <child link="HEAD_LINK1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="10.0" velocity="5.0" lower="-0.5235987755982988" upper="0.7853981633974483"/>
  </joint>
  <joint name="RARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="RARM_LINK0"/>
    <origin xyz="0.0 -0.1835 0.44" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="60.0" velocity="4.0" lower="-3.141592653589793" upper="1.0471975511965976"/>
  </joint>
  <joint name="RARM_JOINT1" type="revolute">
    <parent link="RARM_LINK0"/>
    <child link="RARM_LINK1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="60.0" velocity="4.0" lower="-1.6580627893946132" upper="0.17453292519943295"/>
  </joint>
  <joint name="RARM_JOINT2" type="revolute">
    <parent link="RARM_LINK1"/>
    <child link="RARM_LINK2"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="30.0" velocity="5.0" lower="-1.5707963267948966" upper="1.5707963267948966"/>
  </joint>
  <joint name="RARM_JOINT3" type="revolute">
    <parent link="RARM_LINK2"/>
    <child link="RARM_LINK3"/>
    <origin xyz="0.0 0.0 -0.25" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="45.0" velocity="4.0" lower="-2.356194490192345" upper="0.0"/>
  </joint>
  <joint name="RARM_JOINT4" type="revolute">
    <parent link="RARM_LINK3"/>
    <child link="RARM_LINK4"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="15.0" velocity="5.0" lower="-1.5707963267948966" upper="1.5707963267948966"/>
  </joint>
  <joint name="RARM_JOINT5" type="revolute">
    <parent link="RARM_LINK4"/>
    <child link="RARM_LINK5"/>
    <origin xyz="0.0 0.0 -0.25" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="15.0" velocity="5.0" lower="-1.5707963267948966" upper="1.5707963267948966"/>
  </joint>
  <joint name="RARM_JOINT6" type="revolute">
    <parent link="RARM_LINK5"/>
    <child link="RARM_LINK6"/>
    <origin xyz="0.0 0.0 -0.08" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="10.0" velocity="5.0" lower="-0.3490658503988659" upper="1.0471975511965976"/>
  </joint>
  <joint name="LARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="LARM_LINK0"/>
    <origin xyz="0.0 0.1835 0.44" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="60.0" velocity="4.0" lower="-3.141592653589793" upper="1.0471975511965976"/>
  </joint>
  <joint name="LARM_JOINT1" type="revolute">
    <parent link="LARM_LINK0"/>
    <child link="LARM_LINK1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="60.0" velocity="4.0" lower="-0.17453292519943295" upper="1.6580627893946132"/>
  </joint>
  <joint name="LARM_JOINT2" type="revolute">
    <parent link="LARM_LINK1"/>
    <child link="LARM_LINK2"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="30.0" velocity="5.0" lower="-1.5707963267948966" upper="1.5707963267948966"/>
  </joint>
  <joint name="LARM_JOINT3" type="revolute">
    <parent link="LARM_LINK2"/>
    <child link="LARM_LINK3"/>
    <origin xyz="0.0 0.0 -0.25" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="45.0" velocity="4.0" lower="-2.356194490192345" upper="0.0"/>
  </joint>
  <joint name="LARM_JOINT4" type="revolute">
    <parent link="LARM_LINK3"/>
    <child link="LARM_LINK4"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="15.0" velocity="5.0" lower="-1.5707963267948966" upper="1.5707963267948966"/>
  </joint>
  <joint name="LARM_JOINT5" type="revolute">
    <parent link="LARM_LINK4"/>
    <child link="LARM_LINK5"/>
    <origin xyz="0.0 0.0 -0.25" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="15.0" velocity="5.0" lower="-1.5707963267948966" upper="1.5707963267948966"/>
  </joint>
  <joint name="LARM_JOINT6" type="revolute">
    <parent link="LARM_LINK5"/>
    <child link="LARM_LINK6"/>
    <origin xyz="0.0 0.0 -0.08" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="10.0" velocity="5.0" lower="-0.3490658503988659" upper="1.0471975511965976"/>
  </joint>
</robot>
