# A 0.25 m x 0.05 m step-over for HRP-2: the paper's profile with the step-over parameters
# the planner's search chose for samples/paper-25x5.yaml (beyond the paper's 0.20 m). Every
# field not set here is the paper's (profiles/paper.yaml); no limit or margin is changed.
# Found by the parameter search (planner/search: a long TPE study, then CMA-ES around its
# best point, seed 0), and checked by stepover verify. With the double support
# pinned, planning with it needs no search: stepover plan samples/paper-25x5.yaml.
name: paper-25x5
step_over:
  single_support: 1.984613
  double_support: 0.05065
  leading:
    time_factors: [3.12162, 4.81604, 1.14841, 4.72981]
    omega1_deg: 20.11624
    omega2_deg: 9.316862
  trailing:
    time_factors: [3.00921, 1.47252, 0.709695, 2.78945]
    omega1_deg: -18.592513
    omega2_deg: -10.223714
    lift: [0.569904, 0.054139, 0.813492]
  swing_cap_above_box: 0.048792
  waist_yaw_deg: 39.197626
  chest_pitch_deg: 5.296177
  arm_pitch_back_deg: 36.081535
  root_drop: 0.036804
  tall:
    height: null              # this profile's own single support and waist turn
  zmp_lead: [0.100956, 0.086997]
  hip_rise: [0.075882, 0.302347]
feasibility:
  root_height_span: 0.151915
  step_length: 0.550902
  root_height: 0.663702
