# Size variant of paper.yaml: 3 UAVs. A polygon needs 4 or more, so the three fly
# line abreast, the members 2.83 m left and right of the central UAV (the
# paper's d0). Spawned on the same line (start angle 90 deg: left, right).
# Same world family as paper.yaml (the forest is regenerated per run by
# swarm-eval from ../worlds/paper_forest.gen.yaml), same POIs and settings.
name: paper-3
description: 3 UAVs line abreast (central UAV 1 in the middle, 2.83 m to each side) through the 110-cylinder forest
world: ../worlds/paper_forest.yaml
vehicle: ../vehicles/hummingbird.yaml

swarm:
  count: 3
  central_id: 1
  spawn_radius_m: 2.83
  spawn_start_angle_rad: 1.5707963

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
  formation: {shape: line, edge_length_m: 2.83}
  poi_file: ../pois/paper_pois.csv
  planner: {time_limit_s: 30.0}
