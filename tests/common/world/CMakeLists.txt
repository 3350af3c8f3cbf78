# Unit tests of common/world (swarm_world).
swarm_add_test(NAME world_spec_test SOURCES world_spec_test.cpp
  LIBS swarm_world LABELS unit)
