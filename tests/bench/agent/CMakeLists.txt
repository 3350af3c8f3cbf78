# Benchmarks of the agent's flight math (not tests; output in build/bin/bench).
swarm_add_benchmark(NAME agent_flight_math_bench SOURCES flight_math_bench.cpp
  LIBS agent_core swarm_formation)
