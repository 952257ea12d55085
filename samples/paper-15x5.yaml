# The paper's experiment on the real HRP-2: 0.15 m high, 0.05 m wide (Verrelst et al. 2006, Fig. 6).
obstacle:
  height: 0.15        # O_h, m
  width: 0.05         # O_w, m, along the walking direction
  length: 1.0         # m, lateral extent
  position: [0.80, 0.0]
  yaw_deg: 0.0
robot: hrp2
profile: paper
name: paper-15x5
