# The default scenario: the main job of the README. Five UAVs in the paper's
# square formation (4 m edge, central UAV 1 in the middle) in an empty world.
# Each process reads its own section; paths are relative to this file.
name: default
description: 5 UAVs, square formation with a centre, empty world, short waypoint mission
world: ../worlds/empty.yaml
vehicle: ../vehicles/hummingbird.yaml

swarm:
  count: 5               # UAV ids 1..5 (the launcher's --agents overrides it)
  central_id: 1          # the paper's UAV 1 sits at the geometric centre
  spawn_radius_m: 2.83   # m, 4 m square: half-diagonal 2.83 m (DESIGN.md d0)

simworld:
  mode: lockstep         # lockstep (deterministic) or realtime
  max_duration_s: 300.0  # s simulated; the run stops here at the latest
  progress_period_s: 5.0 # s simulated between progress lines
  lockstep:                  # failure rule: docs/resilience.md
    answer_timeout_s: 0.5    # s wall silent, with DDS liveliness lost -> failed
    stall_timeout_s: 20.0    # s wall silent, though alive for DDS (hung) -> failed
    keepalive_period_s: 0.1  # s wall: the waiting tick is republished this often
    startup_timeout_s: 60.0  # s wall to wait for every agent at start-up
    readmit_failed: true     # a failed agent running again rejoins once its body is down
    max_real_time_factor: 0  # simulated s per wall s at most; 0: as fast as the agents answer

agent:
  heartbeat_period_s: 0.2  # s wall, inside the 1 s liveliness lease
  input_timeout_s: 2.0     # s wall without clock/state before FAILSAFE (>= 0.5)
  odometry_period_s: 0.05  # s simulated between swarm/odometry samples (observers only; 0: every tick)
  membership:
    lost_after_s: 1.0          # s wall, real time: heartbeat age -> peer lost
    rejoin_slot_radius_m: 0.5  # m: a rejoined UAV this close to its slot is in formation again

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
