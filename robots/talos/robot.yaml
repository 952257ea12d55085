# robot.yaml for talos_reduced_box.urdf, written by `stepover robot init`.
# Check these values, found by rules that may not hold for this robot:
#   right_arm: its first joint, arm_right_1_joint, turns about z, not y: the arm swing of the step-over turns it (set step_over.arm_motion: false)
#   left_arm: its first joint, arm_left_1_joint, turns about z, not y: the arm swing of the step-over turns it (set step_over.arm_motion: false)
#   sole: the bounding rectangle of the foot's collision geometry
#   ankle_height: the foot's collision geometry reaches 3.0 mm below the sole frame: the simulated robot stands that much higher than planned
#   leg_layout: the convex outline of the right shank's collision geometry in its sagittal plane
#   knee_min_deg: the paper's 15 deg for HRP-2
name: talos
urdf: package://example-robot-data/robots/talos_data/robots/talos_reduced_box.urdf
joint_names: [leg_left_1_joint, leg_left_2_joint, leg_left_3_joint, leg_left_4_joint, leg_left_5_joint,
  leg_left_6_joint, leg_right_1_joint, leg_right_2_joint, leg_right_3_joint, leg_right_4_joint, leg_right_5_joint,
  leg_right_6_joint, torso_1_joint, torso_2_joint, arm_left_1_joint, arm_left_2_joint, arm_left_3_joint,
  arm_left_4_joint, arm_left_5_joint, arm_left_6_joint, arm_left_7_joint, gripper_left_joint, arm_right_1_joint,
  arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint, arm_right_6_joint, arm_right_7_joint,
  gripper_right_joint, head_1_joint, head_2_joint]
right_leg:
  joints: [leg_right_1_joint, leg_right_2_joint, leg_right_3_joint, leg_right_4_joint, leg_right_5_joint,
    leg_right_6_joint]
  shank_link: leg_right_4_link
  sole_frame: right_sole_link
left_leg:
  joints: [leg_left_1_joint, leg_left_2_joint, leg_left_3_joint, leg_left_4_joint, leg_left_5_joint,
    leg_left_6_joint]
  shank_link: leg_left_4_link
  sole_frame: left_sole_link
chest: [torso_1_joint, torso_2_joint]
head: [head_1_joint, head_2_joint]
right_arm: [arm_right_1_joint, arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint,
  arm_right_6_joint, arm_right_7_joint, gripper_right_joint]
left_arm: [arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint, arm_left_5_joint,
  arm_left_6_joint, arm_left_7_joint, gripper_left_joint]
sole: {length: 0.21, width: 0.13, heel_to_ankle: 0.105, ankle_to_tip: 0.105}
ankle_height: 0.107
leg_layout:
  shin:
  - [0.009957, 0.059278]
  - [0.035899, 0.048076]
  - [0.068075, 0.012447]
  - [0.074459, -0.047097]
  - [0.056961, -0.224824]
  - [0.045283, -0.284087]
  - [0.027699, -0.343529]
  - [0.010123, -0.356707]
  - [-9.2e-05, -0.358122]
  calf:
  - [-9.2e-05, -0.358122]
  - [-0.017775, -0.352893]
  - [-0.027839, -0.343165]
  - [-0.033044, -0.32705]
  - [-0.050081, -0.157897]
  - [-0.05973, 0.005686]
  - [-0.049104, 0.034729]
  - [-0.038702, 0.045849]
  - [-0.013599, 0.058497]
  - [0.009957, 0.059278]
knee_min_deg: 15.0
half_sitting_deg:
  leg: [0.0, 0.0, -23.568848, 49.239706, -25.670858, -0.097861]
  chest: [0.0, 0.387377]
  head: [0.0, 0.0]
  right_arm: [-14.80924, -9.914805, 0.011459, -30.101254, 0.0, 0.0, 5.729578, 0.0]
  left_arm: [14.80924, 9.914805, -0.011459, -30.101254, 0.0, 0.0, 5.729578, 0.0]
