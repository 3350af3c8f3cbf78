# Unit and scenario tests of agent/planner (agent_planner), the local planner.
swarm_add_test(NAME planner_cost_test SOURCES test_planner_cost.cpp
  LIBS agent_planner agent_perception LABELS unit)
swarm_add_test(NAME planner_scenario_test SOURCES test_planner_scenario.cpp
  LIBS agent_planner agent_perception LABELS unit)
target_compile_definitions(planner_scenario_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config/planner")
swarm_add_test(NAME planner_unit_test SOURCES test_planner_unit.cpp test_trajectory_check.cpp
  LIBS agent_planner LABELS unit)
target_compile_definitions(planner_unit_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config/planner")
swarm_add_test(NAME planner_tracking_test SOURCES test_planner_tracking.cpp
  LIBS agent_planner LABELS unit)
target_compile_definitions(planner_tracking_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config/planner")
swarm_add_test(NAME planner_physics_test SOURCES test_planner_physics.cpp
  LIBS agent_planner agent_core simworld_core LABELS unit)
target_compile_definitions(planner_physics_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config/planner")
swarm_add_test(NAME planner_recovery_test SOURCES test_planner_recovery.cpp
  LIBS agent_planner LABELS unit)
target_compile_definitions(planner_recovery_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config/planner")
