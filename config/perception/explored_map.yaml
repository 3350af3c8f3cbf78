# Explored-area map (common/exploredmap, swarm::exploredmap::ExploredMapParams).
# Every key is optional; the values below are the defaults.
resolution_m: 0.4         # OctoMap leaf size [m]
max_range_m: 8.0          # rays cut here: free up to it, no hit [m]
prob_hit: 0.7             # OctoMap default sensor model
prob_miss: 0.4
clamp_min: 0.1192
clamp_max: 0.971
occupied_threshold: 0.5
pixel_stride: 4           # every n-th pixel of each depth frame is inserted
scan_period_s: 0.2        # simulated time between inserted scans; 0 = every frame [s]
