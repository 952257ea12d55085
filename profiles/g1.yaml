# Unitree G1 (29 DoF; the model of example-robot-data's g1_description): the paper's profile
# with the values that are G1's. Every field not set here is the paper's (profiles/paper.yaml).
name: g1
preview:
  com_height: null            # z_c: G1's CoM height at half-sitting (0.653 m)
walking:
  step_width: 0.19            # m, not G1's own 0.237 m (its soles beneath its hips; null):
                              # in the single supports of the step-over the root stands over
                              # the stance foot and the swinging leg leans out from its hip
                              # to its sole, which its ankle roll (+-15 deg, the URDF's)
                              # keeps flat. At 0.237 m that roll passes 15 deg over 0.05 m;
                              # 0.21 m plans 0.05 and 0.10 m and 0.197 m 0.15 m not (0.4 deg
                              # past); 0.19 m plans 0.05-0.15 m. `stepover plan` warns that
                              # it is 47 mm from G1's own (planner/robot_fit.py: 4 cm)
step_over:
  towering:
    height: null              # none: its values are a step-over of HRP-2, not of G1
feasibility:
  step_length_max: null       # G1's own: HRP-2's 0.60 m and 0.095 m scaled by its leg length
  root_height_span: null
