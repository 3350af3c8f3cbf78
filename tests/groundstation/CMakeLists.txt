# Unit tests of the ground station's planning core and commands.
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
swarm_add_test(NAME test_gs_commands
  SOURCES test_commands.cpp
  LIBS groundstation_commands
  LABELS unit)
target_compile_definitions(test_gs_commands PRIVATE
  GS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  GS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/groundstation")
swarm_add_test(NAME test_gs_hierarchical
  SOURCES test_hierarchical.cpp
  LIBS groundstation_core
  LABELS unit)
swarm_add_test(NAME test_gs_mission_tracker
  SOURCES test_mission_tracker.cpp
  LIBS groundstation_core
  LABELS unit)
