# robot.yaml for g1_29dof_rev_1_0.urdf, written by `stepover robot init`.
# Check these values, found by rules that may not hold for this robot:
#   right_leg.joints: right_hip_yaw_joint (hip yaw) turns about an axis 10.0 deg off z, its role that of the nearest world axis: turned by the planner as such, it also moves its link about the others
#   right_leg.joints: right_hip_roll_joint (hip roll) turns about an axis 10.0 deg off x, its role that of the nearest world axis: turned by the planner as such, it also moves its link about the others
#   left_leg.joints: left_hip_yaw_joint (hip yaw) turns about an axis 10.0 deg off z, its role that of the nearest world axis: turned by the planner as such, it also moves its link about the others
#   left_leg.joints: left_hip_roll_joint (hip roll) turns about an axis 10.0 deg off x, its role that of the nearest world axis: turned by the planner as such, it also moves its link about the others
#   head: none found (no chain to a leaf within 0.05 m of the x-z plane beside the chest's): no head joint to hold
#   chest: waist_roll_joint: no role in the step-over (neither its yaw nor its pitch), held at half-sitting
#   right_arm: right_shoulder_pitch_joint (shoulder pitch) turns about an axis 16.0 deg off y, its role that of the nearest world axis: turned by the planner as such, it also moves its link about the others
#   left_arm: left_shoulder_pitch_joint (shoulder pitch) turns about an axis 16.0 deg off y, its role that of the nearest world axis: turned by the planner as such, it also moves its link about the others
#   right_leg.sole: no link named like 'sole' beneath the ankle: a frame made on right_ankle_roll_link at the lowest point of its collision geometry beneath the ankle
#   left_leg.sole: no link named like 'sole' beneath the ankle: a frame made on left_ankle_roll_link at the lowest point of its collision geometry beneath the ankle
#   sole: the bounding rectangle of the foot's collision geometry
#   sole: the foot's collision geometry stands on 81% of its rectangle (within 0.5 mm of its lowest point): in simulation the foot rocks on it; prefer a URDF whose feet collide as flat boxes
#   leg_layout: the convex outline of the right shank's collision geometry in its sagittal plane (left out, the loader derives the same)
#   half_sitting_deg: the legs bent to 0.9 of their straight length, the upper body at zero
#   knee_min_deg: the paper's 15 deg for HRP-2
name: g1
urdf: package://example-robot-data/robots/g1_description/urdf/g1_29dof_rev_1_0.urdf
joint_names: [left_hip_pitch_joint, left_hip_roll_joint, left_hip_yaw_joint, left_knee_joint, left_ankle_pitch_joint,
  left_ankle_roll_joint, right_hip_pitch_joint, right_hip_roll_joint, right_hip_yaw_joint, right_knee_joint,
  right_ankle_pitch_joint, right_ankle_roll_joint, waist_yaw_joint, waist_roll_joint, waist_pitch_joint,
  left_shoulder_pitch_joint, left_shoulder_roll_joint, left_shoulder_yaw_joint, left_elbow_joint,
  left_wrist_roll_joint, left_wrist_pitch_joint, left_wrist_yaw_joint, right_shoulder_pitch_joint,
  right_shoulder_roll_joint, right_shoulder_yaw_joint, right_elbow_joint, right_wrist_roll_joint,
  right_wrist_pitch_joint, right_wrist_yaw_joint]
right_leg:
  joints: [right_hip_yaw_joint, right_hip_roll_joint, right_hip_pitch_joint, right_knee_joint, right_ankle_pitch_joint,
    right_ankle_roll_joint]
  shank_link: right_knee_link
  sole_frame: right_leg_sole
  sole:
    link: right_ankle_roll_link
    offset: [0.0, 0.0, -0.035]
left_leg:
  joints: [left_hip_yaw_joint, left_hip_roll_joint, left_hip_pitch_joint, left_knee_joint, left_ankle_pitch_joint,
    left_ankle_roll_joint]
  shank_link: left_knee_link
  sole_frame: left_leg_sole
  sole:
    link: left_ankle_roll_link
    offset: [0.0, 0.0, -0.035]
chest: [waist_yaw_joint, waist_roll_joint, waist_pitch_joint]
right_arm: [right_shoulder_pitch_joint, right_shoulder_roll_joint, right_shoulder_yaw_joint, right_elbow_joint,
  right_wrist_roll_joint, right_wrist_pitch_joint, right_wrist_yaw_joint]
left_arm: [left_shoulder_pitch_joint, left_shoulder_roll_joint, left_shoulder_yaw_joint, left_elbow_joint,
  left_wrist_roll_joint, left_wrist_pitch_joint, left_wrist_yaw_joint]
sole: {length: 0.18, width: 0.07, heel_to_ankle: 0.055, ankle_to_tip: 0.125}
ankle_height: 0.035
leg_layout:
  shin:
  - [0.002032, 0.040003]
  - [0.06392, 0.016556]
  - [0.05346, -0.153269]
  - [0.03274, -0.307413]
  - [0.029118, -0.313209]
  - [0.022543, -0.315073]
  calf:
  - [0.022543, -0.315073]
  - [-0.005294, -0.31106]
  - [-0.011973, -0.302654]
  - [-0.033605, -0.173372]
  - [-0.039897, 0.000587]
  - [-0.035832, 0.017626]
  - [-0.029278, 0.027196]
  - [-0.015043, 0.037073]
  - [0.002032, 0.040003]
knee_min_deg: 15.0
half_sitting_deg:
  leg: [0.0, 0.0, -24.12338, 51.797314, -27.673934, 0.0]
  chest: [0.0, 0.0, 0.0]
  right_arm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  left_arm: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
