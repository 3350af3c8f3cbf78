# Unit tests of simworld/core (simworld_core).
set(SIMWORLD_TEST_DEFS SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

swarm_add_test(NAME test_simworld_dynamics SOURCES test_dynamics.cpp
  LIBS simworld_core LABELS unit)

swarm_add_test(NAME test_simworld_world SOURCES test_world.cpp
  LIBS simworld_core LABELS unit)
target_compile_definitions(test_simworld_world PRIVATE ${SIMWORLD_TEST_DEFS})

swarm_add_test(NAME test_simworld_depth SOURCES test_depth.cpp
  LIBS simworld_core LABELS unit)

swarm_add_test(NAME test_simworld_collisions SOURCES test_collisions.cpp
  LIBS simworld_core LABELS unit)

swarm_add_test(NAME test_simworld_tick_walls SOURCES test_tick_walls.cpp
  LIBS simworld_core LABELS unit)
