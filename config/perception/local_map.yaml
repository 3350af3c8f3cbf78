# Agent local map (agent/perception, swarm::perception::LocalMapParams).
# Every key is optional; the values below are the defaults.
window:
  resolution_m: 0.1            # voxel edge [m]
  size_m: [10.0, 10.0, 4.0]    # rolling window extent x, y, z [m] (paper's local submap)
  recenter_threshold_m: 1.0    # recentre an axis once the UAV is this far off-centre [m]
integration:
  prob_hit: 0.7                # P(occupied | endpoint) (OctoMap default)
  prob_miss: 0.4               # P(occupied | ray passed)
  clamp_min: 0.12              # log-odds clamping, as probabilities
  clamp_max: 0.97
  occupied_threshold: 0.5
  min_range_m: 0.1             # closer depths are ignored [m]
  max_range_m: 5.0             # depth along the optical axis; free up to here [m]
  pixel_stride: 1              # every n-th pixel for obstacle endpoints
  invalid_as_max_range: false  # depth 0 = no information (true: free up to max range)
  occlusion_padding_m: 0.5     # unseen voxels this far behind a surface count occupied until seen [m]
esdf:
  unknown_policy: free         # free | occupied: unseen voxels in the ESDF
  max_distance_m: 2.0          # distances saturate here [m]; keep above the planner's tau
