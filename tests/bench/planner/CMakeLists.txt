# Benchmark of one local-planner replan (5-UAV formation scene, ESDF collision).
swarm_add_benchmark(NAME planner_bench SOURCES planner_bench.cpp
  LIBS agent_planner agent_perception)
target_include_directories(planner_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../agent/planner)
target_compile_definitions(planner_bench PRIVATE
  SWARM_PLANNER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../config/planner")
