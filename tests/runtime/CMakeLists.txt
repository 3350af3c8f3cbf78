# Unit tests of the agent's tick without DDS (agent/runtime).
swarm_add_test(NAME agent_runtime_test
  SOURCES tick_ready_test.cpp peer_selection_test.cpp tick_step_test.cpp tick_rules_test.cpp
  LIBS agent_runtime LABELS unit)
