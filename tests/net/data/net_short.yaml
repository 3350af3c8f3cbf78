# Short mission for the multi-host delay test (tests/net): the default scenario
# (config/scenarios/default.yaml) with one waypoint out and back instead of
# three, because at 50 ms per link every lockstep tick costs a network round
# trip. Each process reads its own section; paths are relative to this file.
name: default
description: 5 UAVs, square formation with a centre, empty world, one 4 m waypoint out and back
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

groundstation:
  ready_timeout_s: 60.0    # s wall to wait for every agent to hold the mission
  execute_margin_s: 1.0    # s sim between the EXECUTE command and its effect
  progress_period_s: 5.0   # s wall between progress lines

mission:
  mission_id: 1
  cruise_speed_mps: 2.0
  flight_time_budget_s: 1200.0
  takeoff_duration_s: 5.0   # s from EXECUTE to the start of the route (a 2 m climb)
  cruise_altitude_m: 2.0    # m above home at the ends of the route
  formation: {shape: polygon, edge_length_m: 4.0}   # square + centre, 4 m edge (paper)
  waypoints:               # one waypoint out and back: a lockstep tick costs a
    - {position: [4.0, 0.0, 2.0], service_time_s: 0.5}   # network round trip (~110 ms at 50 ms delay)
