# Perception benchmarks (frame integration + ESDF update, distance queries).
swarm_add_benchmark(NAME bench_perception
  SOURCES bench_local_map.cpp
  LIBS agent_perception perception_test_scene)
