# Collective perception in flight (test_map_share_flight.py): three UAVs
# line abreast (3 m apart; a formation of two cannot keep its central UAV at
# the centroid of the slots) fly 8 m east and back. When the route starts,
# the trunk of map_share_world.yaml is in view of UAVs 1 and 2 but not of
# UAV 3 (south); UAV 3's camera sees it only on the way back, when the
# turned formation puts UAV 3 on the north side. With map sharing on, UAV
# 3's local map holds the trunk from its peers' updates seconds before that.
name: map_share_flight
world: map_share_world.yaml
vehicle: ../../../config/vehicles/hummingbird.yaml
swarm:
  count: 3
  central_id: 1
  spawn_radius_m: 3.0
  spawn_start_angle_rad: 1.5707963   # UAV 2 north, UAV 3 south of home
simworld:
  max_duration_s: 120.0
  # The test asserts on map contents, not on failure handling: on a loaded
  # CI machine an agent may not run for seconds, and lockstep waits for it.
  lockstep: {answer_timeout_s: 20.0, stall_timeout_s: 60.0, startup_timeout_s: 60.0}
mission:
  mission_id: 22
  cruise_speed_mps: 2.0
  flight_time_budget_s: 300.0
  takeoff_duration_s: 6.0
  cruise_altitude_m: 2.5
  formation: {shape: line, edge_length_m: 3.0}
  waypoints:
    - {position: [8.0, 0.0, 2.5]}
agent:
  input_timeout_s: 30.0  # longer than simworld's answer timeout (long_hover.yaml says why)
  map_share: {enabled: true}
