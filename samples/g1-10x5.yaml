# Unitree G1 stepping over a 0.10 m high, 0.05 m wide obstacle (profiles/g1.yaml).
obstacle:
  height: 0.10        # O_h, m
  width: 0.05         # O_w, m, along the walking direction
  length: 1.0         # m, lateral extent
  position: [0.80, 0.0]
  yaw_deg: 0.0
robot: g1
profile: g1
name: g1-10x5
