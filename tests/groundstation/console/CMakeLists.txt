# swarm-console: unit tests of the DDS-free core (access rule and token,
# parameters, command requests, the page's JSON state, the thread hand-over,
# the mission editor's plan requests, each UAV's link quality, the prizes of
# an observed mission, the explored-map layer),
# and one process-level test of the executable on a real swarm.
swarm_add_test(NAME test_console_core
  SOURCES test_access.cpp test_params.cpp test_command_request.cpp test_console_model.cpp
          test_state_channel.cpp test_mission_editor.cpp test_link_quality.cpp
          test_prize_book.cpp test_explored_layer.cpp
  LIBS swarm_console_core swarm_test_support
  LABELS unit)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Domain 176. The hover, the page and the way home take about a minute of
# wall time on 2 cores; the timeout leaves room for a loaded machine. The
# screenshot stays in build/test-output/console.
add_test(NAME console.on_swarm
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_console_mission.py
          --bin-dir ${CMAKE_BINARY_DIR}/bin --domain-id 176
          --out-dir ${CMAKE_BINARY_DIR}/test-output/console)
set_tests_properties(console.on_swarm PROPERTIES
  LABELS integration TIMEOUT 600
  ENVIRONMENT "CYCLONEDDS_URI=${SWARM_LOCAL_DDS_URI}")
