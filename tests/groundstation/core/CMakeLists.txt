# Unit tests of groundstation/core (groundstation_core): the PC-TSP-TW MILP
# against brute force, POI input, fleet selection, the hierarchical planner,
# the mission tracker, the commands' shared sequence numbers, the live
# explored map.
swarm_add_test(NAME test_gs_milp_brute_force
  SOURCES test_milp_brute_force.cpp
  LIBS groundstation_core
  LABELS unit)
swarm_add_test(NAME test_gs_poi_io
  SOURCES test_poi_io.cpp
  LIBS groundstation_core
  LABELS unit)
swarm_add_test(NAME test_gs_fleet_selection
  SOURCES test_fleet_selection.cpp
  LIBS groundstation_core
  LABELS unit)
swarm_add_test(NAME test_gs_hierarchical
  SOURCES test_hierarchical.cpp
  LIBS groundstation_core
  LABELS unit)
swarm_add_test(NAME test_gs_mission_tracker
  SOURCES test_mission_tracker.cpp
  LIBS groundstation_core
  LABELS unit)
swarm_add_test(NAME test_gs_command_sequence
  SOURCES test_command_sequence.cpp
  LIBS groundstation_core
  LABELS unit)
# The exact method (bidirectional DSSR) and the heuristic method against
# brute force, and the exact method against published benchmark optima.
swarm_add_test(NAME test_gs_optw_exact
  SOURCES test_optw_exact.cpp
  LIBS groundstation_core
  LABELS unit)
target_compile_definitions(test_gs_optw_exact PRIVATE
  GS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/groundstation")
swarm_add_test(NAME test_gs_fleet_mission
  SOURCES test_fleet_mission.cpp
  LIBS groundstation_core SQLite::SQLite3
  LABELS unit)
# The tour timed with the central reference (stop-to-stop leg model, arrivals
# and radius entries against the reference the agents fly).
swarm_add_test(NAME test_gs_tour_timing
  SOURCES test_tour_timing.cpp
  LIBS groundstation_core
  LABELS unit)
# The live explored map against the merge of per-UAV maps of the same
# content, and on hostile updates.
swarm_add_test(NAME test_gs_live_explored_map
  SOURCES test_live_explored_map.cpp
  LIBS groundstation_core swarm_test_support
  LABELS unit)
