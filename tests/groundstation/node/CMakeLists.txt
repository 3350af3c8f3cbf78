# The ground station's dispatch node in-process against synthetic agents
# (domains 177 and 178): the mission commands' shared sequence numbers and
# an ABORT before EXECUTE.
swarm_add_test(NAME test_dispatch_dds
  SOURCES test_dispatch_dds.cpp
  LIBS groundstation_dispatch
  LABELS integration
  DDS)
