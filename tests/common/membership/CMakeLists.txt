# Unit tests of common/membership (swarm_membership): failure detection and
# central election.
swarm_add_test(NAME test_membership SOURCES test_membership.cpp
  LIBS swarm_membership LABELS unit)
