# 3D: a regular tetrahedron of 3 m edge around the central UAV.
shape: tetrahedron
uav_count: 5
edge_length_m: 3.0
