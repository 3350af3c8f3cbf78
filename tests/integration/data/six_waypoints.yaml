# Issue 4 acceptance scenario: 5 UAVs in the paper's 4 m square with the
# central UAV in the middle fly 6 waypoints in an empty world at 2 m/s.
name: six_waypoints
world: ../../../config/worlds/empty.yaml
vehicle: ../../../config/vehicles/hummingbird.yaml
swarm: {count: 5, central_id: 1}
simworld:
  max_duration_s: 400.0
mission:
  mission_id: 4
  cruise_speed_mps: 2.0
  takeoff_duration_s: 8.0
  cruise_altitude_m: 2.0
  formation: {shape: polygon, edge_length_m: 4.0}
  waypoints:
    - {position: [12.0, 0.0, 2.0], service_time_s: 2.0}
    - {position: [20.0, 8.0, 3.0], service_time_s: 2.0}
    - {position: [12.0, 16.0, 2.5]}
    - {position: [0.0, 16.0, 2.0], service_time_s: 3.0}
    - {position: [-8.0, 8.0, 2.0]}
    - {position: [-4.0, 2.0, 2.0], service_time_s: 2.0}
agent:
  # The flight stack alone (issue 4): the UAVs track their formation slots
  # on the min-snap reference without local replanning.
  flight_manager: {local_planning: false}
