# Unit tests of simworld/lockstep (simworld_lockstep): who is live, who
# answered, writer liveliness.
swarm_add_test(NAME test_lockstep SOURCES test_lockstep.cpp test_writer_liveliness.cpp
  LIBS simworld_lockstep LABELS unit)
