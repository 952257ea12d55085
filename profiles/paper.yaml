# The paper's parameters (Verrelst et al. 2006) and HRP-2's pattern-generator defaults
# (jrl-walkgen). "chosen" marks a value the paper does not give.
name: paper
preview:                      # section II, Kajita et al. 2003
  com_height: 0.814           # z_c, m (HRP-2; null: the robot's CoM height at half-sitting,
                              # and a value 2 cm or more from the robot's is warned of)
  dt: 0.005                   # T, s
  preview_time: 1.6           # s: NL = 320 samples
  q_error: 1.0                # LQ weight on the ZMP error (Kajita et al. 2003)
  r_input: 1.0e-9             # LQ weight on the jerk (chosen: HRP-2's generator uses 1e-6,
                              # whose cart-table ZMP misses the 20 ms double-support
                              # transitions by 3 cm; 1e-9 by 1.5 mm, same CoM accelerations)
  second_stage: true          # Fig. 1: re-feed the multibody ZMP error
  second_stage_passes: 2      # passes of the second stage on the remaining error (chosen:
                              # one leaves 1.4 cm during the step-over swing, two 0.9 cm)
margins:                      # section III-A: 0.15 x 0.05 becomes 0.18 x 0.11
  height: 0.03                # S_h, m
  width: 0.03                 # S_w, m, each side
  leg_clearance: 0.02         # m between the legs: soles, shank outlines, thighs (chosen: the
                              # soles stand 0.05 m apart at the 0.19 m step width; crossing
                              # or touching feet come to 0)
walking:                      # section IV
  step_length: 0.23           # m, normal step
  step_width: 0.19            # m, feet at y = +/-0.095
  single_support: 0.78        # s
  double_support: 0.02        # s
  step_height: 0.05           # m, swing height of a normal step (chosen)
  start_duration: 2.3         # s standing before the first step: >= preview window + ZMP shift
  end_duration: 2.0           # s standing after the last step, the CoM coming to rest (chosen)
  recovery_steps: 2           # steps after the step-over before stopping (chosen)
  first_leg: auto             # the leg that steps over first: right, left, or auto (the
                              # adaptive motion): the right one over an obstacle turned to
                              # the left (yaw >= 0), the left one over one turned to the right
                              # (the other way round, the foot turning in the approach's last
                              # step sweeps its heel onto the other sole)
  turn_max_deg: 15.0          # the most a foot turns in one approach step (chosen: turned
                              # 30-45 deg in one step beside the other foot, the shanks touch
                              # in simulation; planner/approach.py)
  zmp_shift: 0.6              # s for the ZMP to go from between the feet onto the first
                              # stance foot, and back after the last step (chosen)
step_over:                    # sections III-B and IV
  single_support: 1.5         # s, step-over steps and the steps just before and after
  double_support: 0.04        # s
  leading:                    # the first leg over the obstacle
    time_factors: [2.0, 3.7, 1.0, 3.0]  # lift-off-P1, P1-cap, cap-P2, P2-touch-down
    omega1_deg: 20.0          # foot rotation at P1, toe up positive (chosen)
    omega2_deg: 10.0          # foot rotation at P2 (chosen)
    lift: [0.0, 0.0, 0.0]     # the lift point, an extra point of eqs. (7a)-(7b) on [t0, t1]:
                              # at this fraction of it, m behind the lift-off point, this
                              # fraction of Z_P1 high (height 0: none, the paper's data sets)
  trailing:                   # the second leg
    time_factors: [3.0, 2.7, 1.0, 3.0]  # (chosen: with the first leg's factors its knee
                              # folds at 5.5 rad/s, past the 4.5 rad/s limit)
    omega1_deg: -20.0         # at P1: toe down, heel up behind the obstacle (chosen)
    omega2_deg: 0.0           # at P2 (chosen)
    lift: [0.0, 0.0, 0.0]     # none (the adaptive motion sets it, lift_point below)
  swing_cap_above_box: 0.04   # m, cap of the swing above the box top and P1, P2 (chosen)
  touchdown_points: 5         # extra points of eq. (8) on [t2, t3], >= 4 (chosen)
  cap_points: 4               # extra points of eq. (8) on each side of the cap (chosen)
  zmp_at_sole_centre: true    # section IV: ZMP in the middle of the foot
  waist_yaw_deg: 25.0         # waist rotation during the double support over the obstacle
  chest_pitch_deg: 0.0        # chest pitch during the step-over (chosen)
  arm_motion: true            # Fig. 5: arms to the back to shift the CoG forward
  arm_pitch_back_deg: 30.0    # shoulder pitch added during the step-over (chosen)
  record_without_arms: false  # also plan the hip without the arm motion, for Fig. 5
  root_drop: 0.0              # m the root goes below Z_hDS through the step-over steps (the
                              # adaptive motion sets it where a landing leg overstretches)
  adapt_rotations: true       # the adaptive motion: a foot rotation of eq. (6) that would
                              # bring the swing sole's lowest corner under sole_lift times the
                              # ankle's height is scaled towards flat (planner/adaptation.py;
                              # over 0.05 m the paper's 20 deg swings the heel 11 mm deep)
  sole_lift: 0.5              # fraction (chosen: the paper's swings keep 0.70; a heel that
                              # grazes the ground drags the measured ZMP off the stance foot)
  adaptation_rounds: 4        # the adaptive motion: a step-over swing whose leg joints turn
                              # faster than verify's reserve gets time factors from the speeds
                              # its parts need, and one whose ankle pitch leaves its range a
                              # foot rotation that brings it back; then it is planned again,
                              # up to this many times (0: the profile's own swings; chosen)
  lift_point: [0.3, 0.06, 0.54]  # the adaptive motion: a second leg whose shank or calf
                              # comes inside the safety box before P1 gets this lift point
                              # (fraction of [t0, t1], m behind its lift-off, fraction of
                              # Z_P1 high): the foot rises behind itself before going on to
                              # P1 (chosen: over 0.20 m the hip passes over the obstacle while
                              # the foot is still behind it, and the folding knee lowers the
                              # shank 13 mm into the box with eqs. (7) alone; [0, 0, 0]: never)
  tall:                       # obstacles at least this high step over more slowly, the
                              # waist turned further (planner/adaptation.py: for_obstacle)
    height: 0.18              # m of O_h (null: none; chosen: between the paper's 0.15 m
                              # experiment and its 0.20 m simulation)
    single_support: 1.8       # s, in place of step_over.single_support (chosen: over 0.20 m
                              # with 1.5 s the second leg's hip, knee and ankle all turn at
                              # the 95 % reserve and eq. (R) has no time left to share; with
                              # 1.7 s a 0.02 m thin bar's rear shin comes 1.1 mm into the box)
    waist_yaw_deg: 35.0       # in place of step_over.waist_yaw_deg (chosen: with 25 deg the
                              # rear shank comes 5 mm inside the safety box in the double
                              # support; HRP-2's chest yaw turns +-45 deg)
  zmp_lead: [0.0, 0.0]        # m the ZMP goes forward along the rear foot while the first
                              # leg swings, and back along the front foot while the second
                              # swings, from the sole's middle (the adaptive motion sets it,
                              # wide below)
  wide:                       # obstacles at least this wide lead the ZMP through the
                              # step-over (planner/adaptation.py: for_obstacle)
    width: 0.15               # m of O_w (null: none; chosen: between the 0.10 m and 0.20 m
                              # widths of the envelope)
    zmp_lead: [0.06, 0.08]    # in place of step_over.zmp_lead (chosen: over 0.20 m the step
                              # is 0.50 m long and, the ZMP in the middle of each foot, the
                              # hip is 0.45 m behind the first foot as it lands and as far
                              # ahead of the second as it lifts off: both legs overstretch;
                              # [0.06, 0.06] steps over 0.02-0.10 m x 0.20 m too, but not
                              # 0.15 m x 0.15 m)
  hip_rise: [0.0, 0.5]        # m the root rises above Z_hDS in the second step-over step and
                              # the fraction of that step where it peaks, then goes to the
                              # walking height at touch-down (planner/trajectories.py:
                              # root_height; 0: none, the paper's hip)
  towering:                   # obstacles higher than blend_from step over with every value
                              # below blended in linearly with the height, from the
                              # profile's own (after the tall and wide rules; the second
                              # leg's lift from lift_point) at blend_from to these at height,
                              # held above it (planner/adaptation.py: towered)
    height: 0.25              # m of O_h (null: none; these values: a 0.25 m x 0.05 m
                              # step-over found by the parameter search, which verify passes;
                              # the paper tuned its 0.20 m by hand, section IV)
    blend_from: 0.20          # m of O_h (chosen: the paper's simulated 0.20 m, which the
                              # tall rule already steps over)
    single_support: 1.984613  # s
    double_support: 0.05065   # s
    leading:
      time_factors: [3.12162, 4.81604, 1.14841, 4.72981]
      omega1_deg: 20.11624
      omega2_deg: 9.316862
      lift: [0.0, 0.0, 0.0]
    trailing:
      time_factors: [3.00921, 1.47252, 0.709695, 2.78945]
      omega1_deg: -18.592513
      omega2_deg: -10.223714
      lift: [0.569904, 0.054139, 0.813492]
    swing_cap_above_box: 0.048792  # m
    waist_yaw_deg: 39.197626  # (HRP-2's chest yaw turns +-45 deg)
    chest_pitch_deg: 5.296177 # forward (HRP-2's chest pitch: -10 to 45 deg)
    arm_pitch_back_deg: 36.081535
    root_drop: 0.036804       # m
    zmp_lead: [0.100956, 0.086997]  # m
    hip_rise: [0.075882, 0.302347]  # m, fraction
    root_height_span: 0.151915  # m, feasibility.root_height_span
    step_length_extra: 0.200902  # m, feasibility.step_length_extra (0.550902 m over 0.05 m)
feasibility:                  # section III-A
  step_length_max: 0.60       # m (HRP-2's generator; null: the robot's leg length, thigh +
                              # shank, times 1.0, HRP-2's 0.60 m over its 0.60 m leg)
  step_length_increments: 10
  root_height_span: 0.095     # m of root (waist) height below the walking one (HRP-2's
                              # generator, CoM 0.75 to 0.655 m; null: leg length x 0.095/0.60)
  root_height_increments: 10
  delta_ds_fallback: 0.5      # delta_DS of eq. (5) when the look-up table is off
  delta_ds_table: true        # build the delta_DS look-up table with the preview controller
  motion_attempts: 12         # feasible double supports tried until the motion keeps every
                              # bound (Fig. 1's feedback to the planner; chosen)
  step_length_extra: 0.0      # m the steps searched start beyond the minimal one (0: the
                              # paper's search; the towering rule raises it)
  step_length: null           # m: X_aDS pinned (null: searched); the profile.yaml beside a
                              # motion pins the double support the planner chose
  root_height: null           # m: Z_hDS pinned (null: searched)
verify:                       # stepover verify: PyBullet dynamics and the bounds of its checks
  friction: 0.8               # ground friction coefficient (chosen)
  sim_rate: 600.0             # Hz: the simulation step; the 5 ms samples are interpolated
  settle_time: 0.5            # s standing before the motion starts
  hold_time: 2.0              # s simulated after the last sample, last posture held
  position_gain: 0.5          # PyBullet positionGain: position error decays in 1/(rate x gain)
                              # = 3.3 ms, a stiff servo like HRP-2's (chosen)
  velocity_gain: 1.0          # PyBullet velocityGain: the desired joint velocity is tracked
  fall_height: 0.25           # m of WAIST below its plan at which the run stops: fallen
  stabilizer: false           # ZMP feedback at the stance ankle (--stabilizer)
  stabilizer_gain: 1.0        # rad/s of ankle correction per m of ZMP error (chosen, small:
                              # gain x time constant x CoM height must stay below 1)
  stabilizer_time_constant: 0.2  # s, relaxation of the correction back to zero (chosen)
  stabilizer_limit_deg: 2.0   # saturation of the ankle correction (chosen)
  root_height_error_max: 0.05 # m, simulated against planned WAIST height
  tilt_max_deg: 10.0          # WAIST tilt from the vertical
  clearance_min: 0.01         # m, smallest robot-obstacle distance (the plan keeps 0.03)
  zmp_margin_min: 0.01        # m, measured ZMP inside the support polygon (chosen: 0 is a
                              # foot on its edge)
  zmp_error_rms_max: 0.01     # m, measured against planned ZMP, RMS over the run (chosen)
  zmp_error_max: 0.08         # m, largest deviation: the planned ZMP crosses 0.2 m between the
                              # feet in the 20 ms double supports, so a 5 ms lag of the load
                              # transfer already costs 5 cm (chosen)
  slip_max: 0.02              # m, horizontal drift of a standing foot
  sole_depth_max: 0.002       # m, deepest sole corner below the ground (chosen: a loaded sole
                              # sinks 0.01 mm into the simulated ground)
  final_foot_error_max: 0.05  # m, final foot positions against the plan
  touchdown_force_max: 1.5    # peak vertical force at a touch-down, in robot weights (chosen:
                              # section III-B smooths the touch-down against impacts)
  joint_utilisation_max: 0.95 # fraction of the URDF's velocity and effort limits a joint may use:
                              # a motor saturates at 1 (chosen: 5 % reserve); positions may use
                              # their whole range
search:                       # section VI: automatic choice of the step-over parameters
  budget: 0                   # trials when the profile's motion breaks a bound (0: none; the
                              # paper's parameters are fixed; --search-budget N sets it)
  seed: 0                     # Optuna sampler seed: the same input gives the same motion
  sampler: tpe                # tpe (over the whole space) or cmaes (around the start, the
                              # adaptive motion's values or a given profile.yaml's)
  attempts: 3                 # feasible double supports tried in each trial (chosen)
