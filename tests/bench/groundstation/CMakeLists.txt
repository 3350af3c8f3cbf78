# Evaluation of the mission planner on the public OPTW/TSPTW benchmarks
# (../shared/benchmarks); prints a table, not a ctest test.
add_executable(gs_optw_benchmark optw_benchmark.cpp)
swarm_target_settings(gs_optw_benchmark)
target_link_libraries(gs_optw_benchmark PRIVATE groundstation_core)
set_target_properties(gs_optw_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
