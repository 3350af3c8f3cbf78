# Custom offsets in units of edge_length_m, slot 0 (the central UAV) first; it
# must be the centroid of all offsets. x forward along the heading, y left, z up.
shape: custom
uav_count: 5
edge_length_m: 3.0
custom_offsets:
  - {offset: [0.0, 0.0, 0.0]}
  - {offset: [1.0, 0.0, 0.0]}
  - {offset: [0.0, 1.0, 0.0]}
  - {offset: [-1.0, 0.0, 0.0]}
  - {offset: [0.0, -1.0, 0.0]}
