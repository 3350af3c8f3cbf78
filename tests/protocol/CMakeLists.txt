# Protocol state machines: simworld's lockstep bookkeeping, the agent's
# mission state machine.
swarm_add_test(NAME test_protocol SOURCES test_lockstep.cpp test_mission_state.cpp test_membership.cpp
                       test_writer_liveliness.cpp
               LIBS simworld_lockstep agent_mission swarm_membership LABELS unit)
