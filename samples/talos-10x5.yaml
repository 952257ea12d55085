# TALOS stepping over a 0.10 m high, 0.05 m wide obstacle (profiles/talos.yaml).
obstacle:
  height: 0.10        # O_h, m
  width: 0.05         # O_w, m, along the walking direction
  length: 1.0         # m, lateral extent
  position: [0.80, 0.0]
  yaw_deg: 0.0
robot: talos
profile: talos
name: talos-10x5
