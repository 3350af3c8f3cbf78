# The lockstep round trip without computation (simulator stand-in -> N agent
# processes -> simulator) against ddsperf; prints a table, not a ctest test
# (no timed assertions). The smoke test integration.lockstep_bench only
# checks that it completes (tests/integration).
add_executable(lockstep_bench lockstep_bench.cpp lockstep_roles.cpp child_process.cpp
  bench_stats.cpp)
swarm_target_settings(lockstep_bench)
target_link_libraries(lockstep_bench PRIVATE swarm_dds CLI11::CLI11)
set_target_properties(lockstep_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
