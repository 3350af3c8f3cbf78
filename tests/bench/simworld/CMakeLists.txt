# Google Benchmarks of simworld_core: depth frame in the paper world, one
# UAV's physics control tick.
swarm_add_benchmark(NAME bench_simworld SOURCES bench_simworld.cpp LIBS simworld_core)
target_compile_definitions(bench_simworld PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
