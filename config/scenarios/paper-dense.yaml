# A condition the paper does not describe: paper.yaml in a denser forest,
# 150 cylinders instead of 110 in the same 60 m x 25 m area (gaps down to
# 0.8 m between trunks, narrower than the 4 m formation everywhere).
# swarm-eval regenerates the forest per run from paper_forest_dense.gen.yaml.
name: paper-dense
description: 5-UAV square formation through a denser 150-cylinder forest
world: ../worlds/paper_forest_dense.yaml
vehicle: ../vehicles/hummingbird.yaml

swarm:
  count: 5
  central_id: 1
  spawn_radius_m: 2.83

simworld:
  mode: lockstep
  max_duration_s: 600.0
  progress_period_s: 10.0
  lockstep:                  # failure rule: docs/resilience.md
    answer_timeout_s: 0.5    # s wall silent, with DDS liveliness lost -> failed
    stall_timeout_s: 20.0    # s wall silent, though alive for DDS (hung) -> failed
    keepalive_period_s: 0.1  # s wall: the waiting tick is republished this often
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
  cruise_speed_mps: 2.0
  flight_time_budget_s: 900.0
  takeoff_duration_s: 8.0
  cruise_altitude_m: 2.5
  formation: {shape: polygon, edge_length_m: 4.0}
  poi_file: ../pois/paper_pois.csv
  planner: {time_limit_s: 30.0}
