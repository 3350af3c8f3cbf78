# Unit tests of common/world (swarm_world).
swarm_add_test(NAME test_world_spec SOURCES test_world_spec.cpp
  LIBS swarm_world LABELS unit)
