# Unit tests of agent/mission (agent_mission): the mission state machine.
swarm_add_test(NAME agent_mission_state_test SOURCES test_mission_state.cpp
  LIBS agent_mission LABELS unit)
