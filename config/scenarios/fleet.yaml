# Swarm selection from a mixed fleet: 7 agents run (the fleet's 7 UAVs), the
# ground station selects a sensor-complete 4-UAV formation (a triangle around
# the central UAV) for POIs that need thermal and gas
# (config/fleet/mixed_fleet.csv: UAVs 1, 2, 3, 6), derives the cruise speed
# and flight-time budget from its weakest member and plans the tour with
# them; the 3 other agents stand by on the ground. Empty world, a short tour.
name: fleet
description: 4 of 7 UAVs selected by sensors and endurance, empty world, short sensor-tagged tour
world: ../worlds/empty.yaml
vehicle: ../vehicles/hummingbird.yaml

swarm:
  count: 7
  central_id: 1
  spawn_radius_m: 2.83

simworld:
  mode: lockstep
  max_duration_s: 200.0
  progress_period_s: 10.0
  lockstep:
    answer_timeout_s: 0.5
    stall_timeout_s: 20.0
    keepalive_period_s: 0.1
    startup_timeout_s: 120.0

agent:
  heartbeat_period_s: 0.2
  input_timeout_s: 2.0

groundstation:
  ready_timeout_s: 120.0
  execute_margin_s: 1.0
  progress_period_s: 5.0

mission:
  mission_id: 1
  takeoff_duration_s: 8.0
  cruise_altitude_m: 2.0
  fleet:
    file: ../fleet/mixed_fleet.csv
    formation_size: 4
    required_sensors: thermal     # the mission cannot fly without it
    cruise_speed_fraction: 0.5
    reserve_fraction: 0.25
  formation: {shape: polygon, edge_length_m: 4.0}
  poi_file: ../pois/fleet_pois.csv
  planner: {time_limit_s: 10.0}
