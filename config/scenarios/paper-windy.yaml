# A condition the paper does not describe: paper.yaml in wind with sensor
# noise. A 1.6 m/s mean wind with 1 m/s gusts (Gauss-Markov, 2 s), GPS/IMU
# noise on the state estimate and stereo noise on the depth images (the
# simworld defaults of those models, simulation_params.hpp).
name: paper-windy
description: the paper mission in wind and gusts, with state and depth noise
world: ../worlds/paper_forest.yaml
vehicle: ../vehicles/hummingbird.yaml

swarm:
  count: 5
  central_id: 1
  spawn_radius_m: 2.83

simworld:
  simulation:
    gusts: {enabled: true, mean_wind_m_s: [1.5, 0.5, 0.0], gust_std_m_s: 1.0}
    state_noise: {enabled: true}
    camera: {noise_enabled: true}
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
