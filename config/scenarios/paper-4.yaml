# Size variant of paper.yaml: 4 UAVs in a 3D formation, like the paper's Fig. 3
# (a tilted triangle around the central UAV). Cruise altitude 3 m so that the
# trailing member (1.63 m below the centre) flies at 1.37 m.
# Same world family as paper.yaml (the forest is regenerated per run by
# swarm-eval from ../worlds/paper_forest.gen.yaml), same POIs and settings.
name: paper-4
description: 4 UAVs in a 3D formation (tilted triangle around the central UAV) through the 110-cylinder forest
world: ../worlds/paper_forest.yaml
vehicle: ../vehicles/hummingbird.yaml

swarm:
  count: 4
  central_id: 1
  spawn_radius_m: 2.0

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
  cruise_altitude_m: 3.0
  formation:
    shape: custom
    edge_length_m: 4.0
    # An equilateral triangle of 4 m edge (circumradius 2.31 m = d0) around
    # the central UAV, tilted 45 deg about the left axis: the two leading
    # members fly 0.82 m above the centre, the trailing one 1.63 m below it.
    # With the central UAV at the centroid (paper Sec. II) the three members
    # of a 4-UAV swarm are always coplanar with it; tilting that plane makes
    # the formation 3D while no member stands straight above another (the
    # agents land vertically from their slots: stacked slots would land on
    # each other). Ground projections: 2.16, 1.63 and 2.16 m from the centre.
    custom_offsets:
      - {offset: [0.0, 0.0, 0.0]}
      - {offset: [0.204124, 0.5, 0.204124]}
      - {offset: [-0.408248, 0.0, -0.408248]}
      - {offset: [0.204124, -0.5, 0.204124]}
  poi_file: ../pois/paper_pois.csv
  planner: {time_limit_s: 30.0}
