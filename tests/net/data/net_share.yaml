# net_default.yaml with collective perception on (agent.map_share): the
# packet-loss cases (net.loss10, net.loss20) fly it, so swarm/map_update
# crosses the lossy links too and every agent must fuse its peers' updates
# (netns_swarm.sh --expect-map-share). 5 UAVs in the paper's square
# formation (4 m edge, central UAV 1 in the middle) in an empty world.
name: default
description: 5 UAVs, square formation with a centre, empty world, short waypoint mission
world: ../../../config/worlds/empty.yaml
vehicle: ../../../config/vehicles/hummingbird.yaml

swarm:
  count: 5               # UAV ids 1..5 (the launcher's --agents overrides it)
  central_id: 1          # the paper's UAV 1 sits at the geometric centre
  spawn_radius_m: 2.83   # m, 4 m square: half-diagonal 2.83 m (DESIGN.md d0)

simworld:
  mode: lockstep         # lockstep (deterministic) or realtime
  max_duration_s: 300.0  # s simulated; the run stops here at the latest
  progress_period_s: 5.0 # s simulated between progress lines
  lockstep:
    answer_timeout_s: 2.0    # s wall before a silent agent is declared failed
    startup_timeout_s: 60.0  # s wall to wait for every agent at start-up

agent:
  heartbeat_period_s: 0.2  # s wall, inside the 1 s liveliness lease
  input_timeout_s: 2.0     # s wall without clock/state before FAILSAFE
  map_share: {enabled: true}  # config/perception/map_share.yaml for the other keys

groundstation:
  ready_timeout_s: 60.0    # s wall to wait for every agent to hold the mission
  execute_margin_s: 1.0    # s sim between the EXECUTE command and its effect
  progress_period_s: 5.0   # s wall between progress lines

mission:
  mission_id: 1
  cruise_speed_mps: 2.0
  flight_time_budget_s: 1200.0
  takeoff_duration_s: 8.0   # s from EXECUTE to the start of the route
  cruise_altitude_m: 2.0    # m above home at the ends of the route
  formation: {shape: polygon, edge_length_m: 4.0}   # square + centre, 4 m edge (paper)
  waypoints:               # visited in this order, starting and ending at home
    - {position: [10.0, 0.0, 2.0], service_time_s: 2.0}
    - {position: [10.0, 10.0, 2.0], service_time_s: 2.0}
    - {position: [0.0, 10.0, 2.0], service_time_s: 2.0}
