# swarm-monitor: unit tests of the DDS-free core on synthetic samples, and a
# process-level test of the executable during a real mission.
swarm_add_test(NAME test_monitor_core
  SOURCES test_sliding_rate.cpp test_qos_compat.cpp test_formation_error.cpp test_mission_progress.cpp
          test_swarm_view.cpp test_render.cpp test_params.cpp
  LIBS swarm_monitor_core
  LABELS unit)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Domain 170 (tests/groundstation/monitor owns 170-175). The mission runs about 60 s of
# wall time on 2 cores; the timeout leaves room for a loaded machine.
add_test(NAME monitor.during_mission
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_monitor_mission.py
          --bin-dir ${CMAKE_BINARY_DIR}/bin --domain-id 170)
set_tests_properties(monitor.during_mission PROPERTIES
  LABELS integration TIMEOUT 600
  ENVIRONMENT "CYCLONEDDS_URI=${SWARM_LOCAL_DDS_URI}")

# The DDS node in-process against synthetic publishers (domains 171, 173).
swarm_add_test(NAME test_monitor_dds
  SOURCES test_monitor_dds.cpp
  LIBS swarm_monitor_node
  LABELS integration
  DDS)
