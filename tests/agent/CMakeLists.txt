# Unit tests of the agent's flight math and of common/formation.
swarm_add_test(NAME formation_metric_test SOURCES formation_metric_test.cpp
  LIBS swarm_formation LABELS unit)
swarm_add_test(NAME formation_allocation_test SOURCES formation_allocation_test.cpp
  LIBS swarm_formation LABELS unit)
swarm_add_test(NAME agent_min_snap_test SOURCES min_snap_test.cpp
  LIBS agent_core LABELS unit)
swarm_add_test(NAME agent_global_reference_test SOURCES global_reference_test.cpp
  LIBS agent_core LABELS unit)
swarm_add_test(NAME agent_formation_frame_test SOURCES formation_frame_test.cpp
  LIBS agent_core LABELS unit)
swarm_add_test(NAME agent_controller_closed_loop_test SOURCES controller_closed_loop_test.cpp
  LIBS agent_core swarm_formation simworld_core LABELS unit)
swarm_add_test(NAME agent_navigation_ekf_test SOURCES navigation_ekf_test.cpp
  LIBS agent_core LABELS unit)
swarm_add_test(NAME agent_flight_params_test SOURCES flight_params_test.cpp
  LIBS agent_core LABELS unit)
target_compile_definitions(agent_flight_params_test PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
swarm_add_test(NAME agent_yaw_steering_test SOURCES yaw_steering_test.cpp
  LIBS agent_flight LABELS unit)
swarm_add_test(NAME agent_late_takeoff_test SOURCES late_takeoff_test.cpp
  LIBS agent_flight LABELS unit)
