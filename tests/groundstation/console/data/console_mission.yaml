# Scenario of the console test: the default swarm beside five trunks
# (console_world.yaml), no ground station (launch_local.sh
# --no-groundstation); swarm-console plans console_pois.csv and dispatches
# it. POI 1's long service keeps the swarm hovering until the test sends it
# home. The agents share their maps, which the console draws.
name: console_mission
world: console_world.yaml
vehicle: ../../../../config/vehicles/hummingbird.yaml
swarm: {count: 5, central_id: 1}
simworld:
  max_duration_s: 3000.0
  lockstep: {answer_timeout_s: 2.0, startup_timeout_s: 60.0}
groundstation:
  ready_timeout_s: 60.0
mission:
  mission_id: 7
  cruise_speed_mps: 2.0
  flight_time_budget_s: 2600.0  # s: the 2000 s hover and the legs fit
  takeoff_duration_s: 8.0
  cruise_altitude_m: 2.0
  formation: {shape: polygon, edge_length_m: 4.0}
  poi_file: console_pois.csv
agent:
  input_timeout_s: 5.0
  map_share: {enabled: true}
