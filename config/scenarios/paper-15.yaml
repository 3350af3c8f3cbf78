# Size variant of paper.yaml: 15 UAVs in a 3D antiprism around the central UAV:
# two regular 7-gons of 2.5 m edge (radius 2.88 m), 2.5 m apart vertically,
# the lower one turned by half a step (d0 = 3.14 m). A flat 14-gon would be
# 11 m wide; the antiprism keeps the swarm about as narrow as the
# paper's. Not the built-in prism: its two polygons stand exactly above each
# other, and the agents land vertically from their slots (stacked slots would
# land on each other); here neighbouring ground projections are 1.28 m apart.
# All 14 members spawn on one ring, in the angular order of their slots
# (common/scenario.hpp) so that the take-off moves of the two layers do not
# cross; 1.5 m spacing keeps it inside the 5 m keep-out disc around home. Cruise altitude 3 m: the lower ring flies at
# 1.75 m.
# Same world family as paper.yaml (the forest is regenerated per run by
# swarm-eval from ../worlds/paper_forest.gen.yaml), same POIs and settings.
name: paper-15
description: 15 UAVs, 3D antiprism (two 7-gons of 2.5 m edge, 2.5 m apart) around the central UAV, through the 110-cylinder forest
world: ../worlds/paper_forest.yaml
vehicle: ../vehicles/hummingbird.yaml

swarm:
  count: 15
  central_id: 1
  spawn_radius_m: 2.88
  min_spawn_spacing_m: 1.5

simworld:
  mode: lockstep
  max_duration_s: 600.0
  progress_period_s: 10.0
  lockstep:                  # failure rule: docs/resilience.md
    answer_timeout_s: 0.5    # s wall silent, with DDS liveliness lost -> failed
    stall_timeout_s: 20.0    # s wall silent, though alive for DDS (hung) -> failed
    keepalive_period_s: 0.1  # s wall: the waiting tick is republished this often
    startup_timeout_s: 300.0  # s wall: start-up of many agents on a loaded machine

agent:
  heartbeat_period_s: 0.2
  input_timeout_s: 2.0

groundstation:
  ready_timeout_s: 300.0
  execute_margin_s: 1.0
  progress_period_s: 5.0

mission:
  mission_id: 1
  cruise_speed_mps: 2.0
  flight_time_budget_s: 900.0
  takeoff_duration_s: 14.0  # s: members climb and move out to a ring up to 4.6 m wide
  cruise_altitude_m: 3.0
  formation:
    shape: custom
    edge_length_m: 1.0   # offsets below in metres
    custom_offsets:
      - {offset: [0.0, 0.0, 0.0]}
      - {offset: [2.595652, 1.25, 1.25]}
      - {offset: [0.641073, 2.808725, 1.25]}
      - {offset: [-1.796247, 2.252422, 1.25]}
      - {offset: [-2.880956, 0.0, 1.25]}
      - {offset: [-1.796247, -2.252422, 1.25]}
      - {offset: [0.641073, -2.808725, 1.25]}
      - {offset: [2.595652, -1.25, 1.25]}
      - {offset: [1.796247, 2.252422, -1.25]}
      - {offset: [-0.641073, 2.808725, -1.25]}
      - {offset: [-2.595652, 1.25, -1.25]}
      - {offset: [-2.595652, -1.25, -1.25]}
      - {offset: [-0.641073, -2.808725, -1.25]}
      - {offset: [1.796247, -2.252422, -1.25]}
      - {offset: [2.880956, 0.0, -1.25]}
  poi_file: ../pois/paper_pois.csv
  planner: {time_limit_s: 30.0}
