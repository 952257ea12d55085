# HRP-2-class humanoid: every figure the URDF generator uses (stepover_cli.robot.urdf_builder).
# Rebuild the URDF and meshes after any change: `stepover robot build robots/hrp2/`.
# Sources of every figure: README.md next to this file.
#
# Units: m, kg, rad/s, N m; angles in degrees only in fields ending in `_deg`.
# Frames: every link frame is axis-aligned with WAIST at zero joint angles (x forward, y left,
# z up). Sided chains are written for the left side (y sign +1); the right side is their
# mirror image in the x-z plane: y offsets change sign, the roll (x) and yaw (z) angles change
# sign (limits become [-upper, -lower], shape rpy_deg becomes [-roll, pitch, -yaw]).
#
# Shapes (collision = visual; the link's mass is spread over its shapes by volume, uniform
# density): `box: [size_x, size_y, size_z]`, `cylinder: [radius, length]` (axis z of the shape
# frame), `sphere: radius`, `prism: {mesh, width, profile_xz}` (a convex polygon in the link's
# x-z plane, listed in order, extruded over `width` along y and written as meshes/<mesh>.obj).
# `xyz` and `rpy_deg` (URDF roll, pitch, yaw) place the shape frame in the link frame (default
# zero).

name: hrp2
urdf_file: hrp2.urdf
mesh_dir: meshes
sides: {R: -1.0, L: 1.0}        # side prefix: y sign; sided chains are written in this order

colors:
  body: [0.82, 0.83, 0.86, 1.0]
  joint: [0.25, 0.35, 0.60, 1.0]
  head: [0.20, 0.20, 0.22, 1.0]

root:
  link: WAIST
  mass: 6.5
  color: body
  shapes:
    - {box: [0.20, 0.26, 0.13], xyz: [0.0, 0.0, 0.035]}

# Chains in URDF joint order (the hrpsys .pos order: RLEG, LLEG, CHEST, HEAD, RARM, LARM).
# Joint i of chain <PREFIX> is <side><PREFIX>_JOINT<i>, its child link <side><PREFIX>_LINK<i>;
# each joint's parent is the previous link (the chain's `parent` for joint 0).
chains:
  - prefix: LEG
    sided: true
    parent: WAIST
    color: body
    joints:
      - # hip yaw
        axis: [0, 0, 1]
        xyz: [0.0, 0.095, -0.015]
        limit_deg: [-50.0, 50.0]
        velocity: 4.0
        effort: 120.0
        mass: 1.0
        color: joint
        shapes:
          - {box: [0.10, 0.09, 0.05], xyz: [0.0, 0.0, 0.0]}
      - # hip roll
        axis: [1, 0, 0]
        xyz: [0.0, 0.0, 0.0]
        limit_deg: [-25.0, 35.0]
        velocity: 4.0
        effort: 200.0
        mass: 1.2
        color: joint
        shapes:
          - {cylinder: [0.05, 0.13], rpy_deg: [0.0, 90.0, 0.0]}
      - # hip pitch; the thigh
        axis: [0, 1, 0]
        xyz: [0.0, 0.0, 0.0]
        limit_deg: [-125.0, 42.0]
        velocity: 4.0
        effort: 250.0
        mass: 3.9
        shapes:
          - {box: [0.13, 0.11, 0.24], xyz: [0.0, 0.0, -0.15]}
      - # knee; the shank, profile after the leg layout of Guan et al. (README.md)
        axis: [0, 1, 0]
        xyz: [0.0, 0.0, -0.30]
        limit_deg: [0.0, 150.0]
        velocity: 4.5
        effort: 300.0
        mass: 1.8
        shapes:
          - prism:
              mesh: shank_knee
              width: 0.10
              # p7, p1, p2, p3, p6
              profile_xz: [[-0.0322, -0.0183], [0.059, 0.1021910173], [0.1021910173, 0.059],
                           [0.118, 0.0], [-0.0163, -0.0939]]
          - prism:
              mesh: shank_shin
              width: 0.10
              # p6, p3, p4, p5
              profile_xz: [[-0.0163, -0.0939], [0.118, 0.0], [0.0772, -0.2253],
                           [-0.0772, -0.2492]]
          - {box: [0.08, 0.08, 0.08], xyz: [0.0, 0.0, -0.26]}
      - # ankle pitch
        axis: [0, 1, 0]
        xyz: [0.0, 0.0, -0.30]
        limit_deg: [-75.0, 42.0]
        velocity: 4.0
        effort: 200.0
        mass: 0.3
        color: joint
        shapes:
          - {cylinder: [0.035, 0.08], rpy_deg: [90.0, 0.0, 0.0]}
      - # ankle roll; the foot, bottom face on the sole plane
        axis: [1, 0, 0]
        xyz: [0.0, 0.0, 0.0]
        limit_deg: [-30.0, 30.0]
        velocity: 4.0
        effort: 150.0
        mass: 1.3
        shapes:
          - {box: [0.24, 0.14, 0.07], xyz: [0.02, 0.0, -0.07]}
    end_frame: {name: SOLE, xyz: [0.0, 0.0, -0.105]}

  - prefix: CHEST
    sided: false
    parent: WAIST
    color: body
    joints:
      - # chest yaw
        axis: [0, 0, 1]
        xyz: [0.0, 0.0, 0.10]
        limit_deg: [-45.0, 45.0]
        velocity: 3.0
        effort: 150.0
        mass: 0.6
        color: joint
        shapes:
          - {cylinder: [0.07, 0.06], xyz: [0.0, 0.0, 0.0]}
      - # chest pitch; the torso with batteries and computers
        axis: [0, 1, 0]
        xyz: [0.0, 0.0, 0.0]
        limit_deg: [-10.0, 45.0]
        velocity: 3.0
        effort: 250.0
        mass: 20.0
        shapes:
          - {box: [0.202, 0.30, 0.46], xyz: [-0.005, 0.0, 0.29]}

  - prefix: HEAD
    sided: false
    parent: CHEST_LINK1
    color: head
    joints:
      - # neck yaw
        axis: [0, 0, 1]
        xyz: [0.0, 0.0, 0.54]
        limit_deg: [-45.0, 45.0]
        velocity: 5.0
        effort: 10.0
        mass: 0.4
        color: joint
        shapes:
          - {cylinder: [0.04, 0.04], xyz: [0.0, 0.0, 0.0]}
      - # neck pitch; the head with its cameras
        axis: [0, 1, 0]
        xyz: [0.0, 0.0, 0.0]
        limit_deg: [-30.0, 45.0]
        velocity: 5.0
        effort: 10.0
        mass: 2.3
        shapes:
          - {box: [0.20, 0.18, 0.20], xyz: [0.01, 0.0, 0.135]}

  - prefix: ARM
    sided: true
    parent: CHEST_LINK1
    color: body
    joints:
      - # shoulder pitch
        axis: [0, 1, 0]
        xyz: [0.0, 0.1835, 0.44]
        limit_deg: [-180.0, 60.0]
        velocity: 4.0
        effort: 60.0
        mass: 0.8
        color: joint
        shapes:
          - {cylinder: [0.05, 0.08], rpy_deg: [90.0, 0.0, 0.0]}
      - # shoulder roll
        axis: [1, 0, 0]
        xyz: [0.0, 0.0, 0.0]
        limit_deg: [-10.0, 95.0]
        velocity: 4.0
        effort: 60.0
        mass: 0.6
        color: joint
        shapes:
          - {cylinder: [0.045, 0.09], rpy_deg: [0.0, 90.0, 0.0]}
      - # shoulder yaw; the upper arm
        axis: [0, 0, 1]
        xyz: [0.0, 0.0, 0.0]
        limit_deg: [-90.0, 90.0]
        velocity: 5.0
        effort: 30.0
        mass: 1.3
        shapes:
          - {cylinder: [0.045, 0.19], xyz: [0.0, 0.0, -0.125]}
      - # elbow
        axis: [0, 1, 0]
        xyz: [0.0, 0.0, -0.25]
        limit_deg: [-135.0, 0.0]
        velocity: 4.0
        effort: 45.0
        mass: 0.5
        color: joint
        shapes:
          - {cylinder: [0.04, 0.08], rpy_deg: [90.0, 0.0, 0.0]}
      - # wrist yaw; the forearm
        axis: [0, 0, 1]
        xyz: [0.0, 0.0, 0.0]
        limit_deg: [-90.0, 90.0]
        velocity: 5.0
        effort: 15.0
        mass: 0.8
        shapes:
          - {cylinder: [0.04, 0.19], xyz: [0.0, 0.0, -0.125]}
      - # wrist pitch; the palm
        axis: [0, 1, 0]
        xyz: [0.0, 0.0, -0.25]
        limit_deg: [-90.0, 90.0]
        velocity: 5.0
        effort: 15.0
        mass: 0.4
        color: joint
        shapes:
          - {box: [0.07, 0.05, 0.09], xyz: [0.0, 0.0, -0.035]}
      - # hand (gripper finger)
        axis: [0, 1, 0]
        xyz: [0.0, 0.0, -0.08]
        limit_deg: [-20.0, 60.0]
        velocity: 5.0
        effort: 10.0
        mass: 0.2
        shapes:
          - {box: [0.04, 0.04, 0.08], xyz: [0.0, 0.0, -0.04]}
