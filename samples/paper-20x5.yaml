# The paper's dynamic-simulation result: 0.20 m high, 0.05 m wide (Verrelst et al. 2006, VI).
obstacle:
  height: 0.20
  width: 0.05
  length: 1.0
  position: [0.80, 0.0]
  yaw_deg: 0.0
robot: hrp2
profile: paper
name: paper-20x5
