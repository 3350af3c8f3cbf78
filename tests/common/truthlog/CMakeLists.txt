# Unit tests of common/truthlog (swarm_truthlog).
swarm_add_test(NAME test_truthlog SOURCES test_truthlog.cpp
  LIBS swarm_truthlog LABELS unit)
