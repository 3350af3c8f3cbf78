# swarm-console parameters (docs/console.md): the defaults, spelled out.
# Use with: swarm-console --config groundstation/console/config/console.yaml
bind_address: 127.0.0.1   # IPv4; another address needs access_token (or --token-file)
port: 8620                # TCP port, 0 = any free one
push_period_s: 0.1        # s wall between two state pushes to the page
trail_spacing_m: 0.25     # m of movement per trail point
trail_points: 600         # longest trail kept per UAV
event_log_size: 200       # events kept
max_stream_clients: 8     # simultaneous pages
command_margin_s: 0.5     # s sim between the newest clock sample and a command's effect
command_wait_s: 5.0       # s wall to wait for the agents' readers
link_window_s: 10.0       # s wall over which each UAV's heartbeat loss is counted
monitor:                  # the monitor's keys (docs/monitor.md)
  heartbeat_lost_s: 1.0
  arrival_radius_m: 1.0
explored:                 # the explored-map layer (docs/console.md)
  enabled: true
  period_s: 1.0           # s wall between two projections of the live map
  max_cells_per_push: 500 # columns changed in one push at most; the rest follow
  max_cells: 20000        # columns drawn at most
  min_z_m: 0.5            # m: leaves whose centre lies lower (the ground) are not drawn
  max_z_m: 100.0          # m: nor those whose centre lies higher
