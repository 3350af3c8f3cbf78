# Fault soak (soak.py): seeded missions with random combinations of the
# fault suite's faults. A 30-mission run is a command (docs/resilience.md).
# The 3-mission check below is registered only with -DSWARM_SOAK_TEST=ON
# and carries the label soak: CI does not run it. At real time its two
# restart missions cost 3.5 min or more, beyond CI's budget; paced at twice
# real time (as fault.gs_restart) it takes about 135 s, but its mission 2
# then has a UAV-UAV contact that is not fixed yet (docs/resilience.md,
# "Fault soak").
# tests/soak uses DDS domain 199 (of tests/fault's 190-199).
option(SWARM_SOAK_TEST "Register the 3-mission fault soak as a ctest (label soak)" OFF)
if(SWARM_SOAK_TEST)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME soak.three_missions
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/soak.py --bin-dir ${CMAKE_BINARY_DIR}/bin
            --missions 3 --seed 1 --domain-id 199 --check)
  # One mission at a time, like the fault suite: lockstep runs as fast as
  # the 2 cores allow and the detection times are wall times.
  set_tests_properties(soak.three_missions PROPERTIES
    LABELS soak TIMEOUT 900 RUN_SERIAL TRUE
    ENVIRONMENT "CYCLONEDDS_URI=${SWARM_LOCAL_DDS_URI}")
endif()
