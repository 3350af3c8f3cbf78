# swarm-eval: unit tests of swarm_eval_core on a synthetic run directory, and
# one short end-to-end run of swarm-eval on the default scenario.
swarm_add_test(NAME test_eval_core
  SOURCES test_eval_core.cpp synthetic_run.cpp
  LIBS swarm_eval_core swarm_truthlog swarm_world swarm_formation opencv::core opencv::imgcodecs
  LABELS unit)

# swarm-eval --scenario default --runs 2 on DDS domains 160-161 (the range
# 160-169 is the evaluation's); two ~15 s missions plus start-up.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME eval.default_two_runs
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_eval_default.py
          --bin-dir ${CMAKE_BINARY_DIR}/bin --domain-id 160)
set_tests_properties(eval.default_two_runs PROPERTIES
  LABELS integration TIMEOUT 600
  ENVIRONMENT "CYCLONEDDS_URI=${SWARM_LOCAL_DDS_URI}")

# The Table II floor tool (groundstation/eval/tools/deviation_floor.py) on
# an analytic case.
add_test(NAME eval.deviation_floor_tool
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_deviation_floor.py)
set_tests_properties(eval.deviation_floor_tool PROPERTIES LABELS unit TIMEOUT 60)
