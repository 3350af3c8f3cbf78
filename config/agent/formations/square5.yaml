# The paper's formation: 4 UAVs on a square of 4 m edge around the central UAV
# (slot 0), d0 = 2.83 m (swarm::agent::FormationSpec).
shape: polygon      # polygon | line | wedge | tetrahedron | prism | custom
uav_count: 5
edge_length_m: 4.0
