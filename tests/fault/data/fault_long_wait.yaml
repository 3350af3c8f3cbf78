# fault_short.yaml with simworld waiting longer for a dead agent (3 s) than
# the agents' input timeout (2 s): the race of the old rule, which the clock
# keep-alive removes (docs/resilience.md). Used by fault.kill_long_wait.
#
# Fault-injection scenario (tests/fault, issue 9): the default swarm (5 UAVs,
# 4 m square with the central UAV 1 in the middle) flies a short route in an
# empty world with the local planner on, so that a run takes well under a
# minute of wall time and the survivors re-form around a lost UAV through the
# planner's formation term over live members and avoid its body.
name: fault_long_wait
world: ../../../config/worlds/empty.yaml
vehicle: ../../../config/vehicles/hummingbird.yaml
swarm: {count: 5, central_id: 1, spawn_radius_m: 2.83}
simworld:
  max_duration_s: 120.0
  progress_period_s: 5.0
  lockstep:
    answer_timeout_s: 3.0    # s wall: silent and DDS liveliness lost -> failed
    stall_timeout_s: 20.0    # s wall: silent though DDS reports it alive -> failed
    keepalive_period_s: 0.1  # s wall: the current tick republished while waiting
    startup_timeout_s: 60.0
agent:
  heartbeat_period_s: 0.2
  # Equal to the shipped scenarios' value: with the clock keep-alive a
  # lockstep wait for a dead agent no longer looks like a lost simulator.
  input_timeout_s: 2.0
  membership: {lost_after_s: 1.0}
groundstation:
  ready_timeout_s: 60.0
  execute_margin_s: 1.0
  progress_period_s: 5.0
mission:
  mission_id: 9
  cruise_speed_mps: 2.0
  flight_time_budget_s: 1200.0
  takeoff_duration_s: 8.0
  cruise_altitude_m: 2.0
  formation: {shape: polygon, edge_length_m: 4.0}
  waypoints:
    - {position: [14.0, 0.0, 2.0], service_time_s: 1.0}
    - {position: [14.0, 10.0, 2.0], service_time_s: 1.0}
    - {position: [4.0, 10.0, 2.0]}
