# TALOS (PAL Robotics; the model of example-robot-data's talos_data): the paper's profile
# with the values that are TALOS's. Every field not set here is the paper's (profiles/paper.yaml).
name: talos
preview:
  com_height: null            # z_c: TALOS's CoM height at half-sitting (0.877 m)
walking:
  step_width: null            # TALOS's stance width at half-sitting (0.17 m: its hips, and
                              # its soles beneath them, are 0.085 m either side)
step_over:
  arm_motion: false           # TALOS's first arm joint (arm_*_1) turns about z, not y: the
                              # paper's shoulder-pitch swing would turn the arms sideways
  waist_yaw_deg: 15.0         # TALOS's hip yaw turns 20 deg inwards (the URDF's range), the
                              # paper's 25 deg would take the rear hip out of its range
  tall:
    waist_yaw_deg: 15.0       # the same for tall obstacles: the paper profile's 35 deg there
                              # takes the rear hip yaw out of its range in every double support
  towering:
    height: null              # none: its values are a step-over of HRP-2, not of TALOS
feasibility:
  step_length_max: 0.60       # HRP-2's (the paper profile's), not TALOS's own 0.705 m (null:
  root_height_span: 0.095     # its 0.705 m leg scaled as HRP-2's, 0.705 and 0.112 m): on that
                              # grid the 0.20 m obstacle plans; on TALOS's own it comes 1-6 mm
                              # into the safety box or past a torque limit (exit 3)
