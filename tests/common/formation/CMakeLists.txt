# Unit tests of common/formation (swarm_formation): the Laplacian metric and its
# gradient, slot allocation, formation shapes.
swarm_add_test(NAME test_formation_shape SOURCES test_formation_shape.cpp
  LIBS swarm_formation LABELS unit)
swarm_add_test(NAME test_formation_metric SOURCES test_formation_metric.cpp
  LIBS swarm_formation LABELS unit)
swarm_add_test(NAME test_formation_allocation SOURCES test_formation_allocation.cpp
  LIBS swarm_formation LABELS unit)
