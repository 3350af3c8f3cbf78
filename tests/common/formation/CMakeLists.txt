# Unit tests of common/formation (swarm_formation).
swarm_add_test(NAME formation_shape_test SOURCES formation_shape_test.cpp
  LIBS swarm_formation LABELS unit)
