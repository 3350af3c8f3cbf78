# Collective perception (agent section `map_share`, common/mapshare,
# swarm::mapshare::MapShareParams). Every key is optional; the values below
# are the defaults. Turn sharing on in a scenario with
#   agent:
#     map_share: {enabled: true}
enabled: false         # publish own map changes on swarm/map_update and fuse the peers'
period_s: 0.5          # simulated time between two updates of one UAV [s]
max_bytes: 8192        # run-stream bytes of one update (<= 16384); the rest waits for the next
fuse_delay_ticks: 1    # lockstep ticks between an update and the tick that fuses it
stale_after_s: 2.0     # an update observed longer ago than this when due is dropped [s]
hold_radius_m: 15.0    # peers' voxels outside the window within this of its centre wait for it [m] (0: dropped)
max_held_voxels: 262144  # most such voxels held at once
