# Process-level tests: real executables on the loopback interface, each test
# on its own DDS domain so that ctest can run them in parallel. Every wait in
# them is bounded; they stop what they start.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

function(swarm_add_process_test name script domain_id timeout labels)
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
            --bin-dir ${CMAKE_BINARY_DIR}/bin ${ARGN})
  set_tests_properties(${name} PROPERTIES
    LABELS "${labels}" TIMEOUT ${timeout}
    ENVIRONMENT "CYCLONEDDS_URI=${SWARM_LOCAL_DDS_URI}")
endfunction()

swarm_add_process_test(integration.cli test_cli.py 152 120 integration)
swarm_add_process_test(integration.loopback test_loopback.py 151 120 integration --domain-id 151)
swarm_add_process_test(integration.launch_kill test_launch_kill.py 150 240 integration --domain-id 150)
swarm_add_process_test(integration.formation_flight test_formation_flight.py 153 600 integration --domain-id 153)
swarm_add_process_test(integration.determinism test_determinism.py 154 900 integration --domain-id 154)
# With swarm-console observing and its page shot at mission time 140 s
# (console-paper.png in the run directory): 3-10 s more wall time, 6 s on
# average (three runs each way, interleaved at a load average of 9-12:
# 70.6, 79.3, 72.4 s against 67.3, 69.2, 68.3 s).
swarm_add_process_test(integration.paper_mission test_paper_mission.py 155 1200 integration --domain-id 155
                       --console-at 140)
# Runs the README's commands on DDS domain 0 (nothing else in the tests uses 0).
swarm_add_process_test(integration.readme test_readme.py 0 900 integration)
swarm_add_process_test(integration.commands test_commands.py 156 600 integration --domain-id 156)
# The swarm selected from a mixed fleet (7 agents, 4 fly), a missing sensor, a rejected mission.
swarm_add_process_test(integration.fleet_mission test_fleet_mission.py 158 400 integration --domain-id 158)
# The lockstep benchmark completes and prints its table (domains 227 and 228:
# the benchmark uses its domain id and the next one for ddsperf).
swarm_add_process_test(integration.lockstep_bench test_lockstep_bench.py 227 300 integration --domain-id 227)
# Collective perception in flight: 3 UAVs, a trunk in UAV 3's map from its
# peers' updates before its own camera sees it (33 s simulated; the test
# took 55 s wall with two compilers running on the 2 cores; domain 159).
swarm_add_process_test(integration.map_share_flight test_map_share_flight.py 159 240 integration --domain-id 159)
