# What the planner needs to know about HRP-2 besides its URDF (sources in README.md).
name: hrp2
urdf: hrp2.urdf
# Column order of the .pos file (the HRP-2 software's and hrpsys's joint order).
joint_names: [RLEG_JOINT0, RLEG_JOINT1, RLEG_JOINT2, RLEG_JOINT3, RLEG_JOINT4, RLEG_JOINT5,
              LLEG_JOINT0, LLEG_JOINT1, LLEG_JOINT2, LLEG_JOINT3, LLEG_JOINT4, LLEG_JOINT5,
              CHEST_JOINT0, CHEST_JOINT1, HEAD_JOINT0, HEAD_JOINT1,
              RARM_JOINT0, RARM_JOINT1, RARM_JOINT2, RARM_JOINT3, RARM_JOINT4, RARM_JOINT5,
              RARM_JOINT6,
              LARM_JOINT0, LARM_JOINT1, LARM_JOINT2, LARM_JOINT3, LARM_JOINT4, LARM_JOINT5,
              LARM_JOINT6]
# Leg joints in the order: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll.
right_leg:
  joints: [RLEG_JOINT0, RLEG_JOINT1, RLEG_JOINT2, RLEG_JOINT3, RLEG_JOINT4, RLEG_JOINT5]
  shank_link: RLEG_LINK3
  sole_frame: RLEG_SOLE
left_leg:
  joints: [LLEG_JOINT0, LLEG_JOINT1, LLEG_JOINT2, LLEG_JOINT3, LLEG_JOINT4, LLEG_JOINT5]
  shank_link: LLEG_LINK3
  sole_frame: LLEG_SOLE
chest: [CHEST_JOINT0, CHEST_JOINT1]          # yaw, pitch
head: [HEAD_JOINT0, HEAD_JOINT1]             # yaw, pitch
right_arm: [RARM_JOINT0, RARM_JOINT1, RARM_JOINT2, RARM_JOINT3, RARM_JOINT4, RARM_JOINT5,
            RARM_JOINT6]                     # shoulder pitch, roll, yaw, elbow, wrist yaw, pitch, hand
left_arm: [LARM_JOINT0, LARM_JOINT1, LARM_JOINT2, LARM_JOINT3, LARM_JOINT4, LARM_JOINT5,
           LARM_JOINT6]
# Sole rectangle in the sole frame: the paper's d_ah^X (heel to ankle) and d_at^X (ankle to tip).
sole: {length: 0.24, width: 0.14, heel_to_ankle: 0.10, ankle_to_tip: 0.14}
ankle_height: 0.105                          # sole to ankle axes (Kaneko et al. 2004)
# Guan et al.'s leg layout, [x, z] in the shank frame (origin on the knee axis, x forward).
leg_layout:
  shin: [[0.059, 0.10219], [0.10219, 0.059], [0.118, 0.0], [0.0772, -0.2253]]
  calf: [[-0.0772, -0.2492], [-0.0163, -0.0939], [-0.0322, -0.0183]]
knee_min_deg: 15.0                           # q_min, the knee-overstretch bound
half_sitting_deg:
  leg: [0.0, 0.0, -26.0, 50.0, -24.0, 0.0]
  chest: [0.0, 0.0]
  head: [0.0, 0.0]
  right_arm: [15.0, -10.0, 0.0, -30.0, 0.0, 0.0, 10.0]
  left_arm: [15.0, 10.0, 0.0, -30.0, 0.0, 0.0, 10.0]
