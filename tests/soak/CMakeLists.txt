# Fault soak (soak.py): seeded missions with random combinations of the
# fault suite's faults. A 30-mission run is a command (docs/resilience.md);
# CI flies three of them (seed 1: a member killed and another restarted, the
# central killed, the ground station restarted with a member restarted and
# another killed). The missions with a restart are paced at twice real
# time, as fault.gs_restart, so the check fits CI's budget; the 30-mission
# run paces them at real time.
# tests/soak uses DDS domain 199 (of tests/fault's 190-199).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME soak.three_missions
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/soak.py --bin-dir ${CMAKE_BINARY_DIR}/bin
          --missions 3 --seed 1 --max-rtf 2 --domain-id 199 --check)
# One mission at a time, like the fault suite: lockstep runs as fast as the
# 2 cores allow and the detection times are wall times.
set_tests_properties(soak.three_missions PROPERTIES
  LABELS soak TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "CYCLONEDDS_URI=${SWARM_LOCAL_DDS_URI}")
