# Unit and scenario tests of the B-spline library and the local planner.
swarm_add_test(NAME bspline_test SOURCES bspline_test.cpp LIBS swarm_bspline LABELS unit)
swarm_add_test(NAME planner_cost_test SOURCES planner_cost_test.cpp
  LIBS agent_planner agent_perception LABELS unit)
swarm_add_test(NAME planner_scenario_test SOURCES planner_scenario_test.cpp
  LIBS agent_planner agent_perception LABELS unit)
target_compile_definitions(planner_scenario_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/planner")
swarm_add_test(NAME planner_unit_test SOURCES planner_unit_test.cpp trajectory_check_test.cpp
  LIBS agent_planner LABELS unit)
target_compile_definitions(planner_unit_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/planner")
swarm_add_test(NAME planner_tracking_test SOURCES planner_tracking_test.cpp
  LIBS agent_planner LABELS unit)
target_compile_definitions(planner_tracking_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/planner")
swarm_add_test(NAME planner_physics_test SOURCES planner_physics_test.cpp
  LIBS agent_planner agent_core simworld_core LABELS unit)
target_compile_definitions(planner_physics_test PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/planner")
