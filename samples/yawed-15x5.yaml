# The paper's 0.15 x 0.05 obstacle turned by 20 degrees and 5 cm off the robot's path.
obstacle:
  height: 0.15
  width: 0.05
  length: 1.0
  position: [0.80, 0.05]
  yaw_deg: 20.0
robot: hrp2
profile: paper
name: yawed-15x5
