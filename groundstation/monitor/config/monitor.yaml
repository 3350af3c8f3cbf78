# swarm-monitor parameters (docs/monitor.md): the defaults, spelled out.
# Use with: swarm-monitor --config groundstation/monitor/config/monitor.yaml
refresh_period_s: 1.0       # s wall between two refreshes / JSON lines
rate_window_s: 2.0          # s wall, sliding window of every rate
discovery_wait_s: 3.0       # s wall, longest observation before a --once snapshot
heartbeat_lost_s: 1.0       # s wall without heartbeat before a UAV is lost (agents send every 0.2 s)
min_heartbeat_rate_hz: 2.0  # Hz, rate_low alert below (0 disables)
min_odometry_rate_hz: 2.0   # Hz, rate_low alert below (0 disables)
min_trajectory_rate_hz: 1.0 # Hz, rate_low alert below while EXECUTING (0 disables)
arrival_radius_m: 1.0       # m, central UAV this close to the next POI has arrived
max_uav_id: 64              # samples with larger UAV ids are rejected
