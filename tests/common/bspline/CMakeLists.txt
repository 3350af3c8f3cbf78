# Unit tests of common/bspline (swarm_bspline).
swarm_add_test(NAME test_bspline SOURCES test_bspline.cpp LIBS swarm_bspline LABELS unit)
