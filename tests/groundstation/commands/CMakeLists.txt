# Unit tests of groundstation/commands (groundstation_commands).
swarm_add_test(NAME test_gs_commands
  SOURCES test_commands.cpp
  LIBS groundstation_commands
  LABELS unit)
target_compile_definitions(test_gs_commands PRIVATE
  GS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  GS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/groundstation")
