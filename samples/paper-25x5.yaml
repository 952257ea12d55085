# Beyond the paper's 0.20 m: 0.25 m high, 0.05 m wide (the towering rule of profiles/paper.yaml).
obstacle:
  height: 0.25
  width: 0.05
  length: 1.0
  position: [0.80, 0.0]
  yaw_deg: 0.0
robot: hrp2
profile: paper
name: paper-25x5
