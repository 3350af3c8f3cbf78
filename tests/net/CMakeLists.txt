# Multi-host and DDS Security tests (label net). They need root: each creates
# its own network namespaces and netfilter rules (never touching the host's
# interfaces) or, for the security cases, runs on the loopback interface.
# Each uses its own DDS domain (180-189) and its own run directory under
# build/net-runs/, so ctest can run them in parallel. Wall times measured on
# the 2-core development machine are in docs/deployment.md; the mission
# timeouts leave room for a machine loaded 3-5x (lockstep slows down, it
# does not fail, when starved of CPU).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# A rogue or legitimate participant for the security tests.
add_executable(swarm-security-probe ${CMAKE_CURRENT_LIST_DIR}/security_probe.cpp)
target_link_libraries(swarm-security-probe PRIVATE swarm_dds CLI11::CLI11)
swarm_target_settings(swarm-security-probe)
set_target_properties(swarm-security-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/tests)

set(SWARM_NET_RUNS ${CMAKE_BINARY_DIR}/net-runs)
set(netns_swarm ${CMAKE_CURRENT_LIST_DIR}/netns_swarm.sh --bin-dir ${CMAKE_BINARY_DIR}/bin)

function(swarm_add_net_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS net TIMEOUT ${timeout})
endfunction()

# The link emulation itself (no netem in this kernel): UDP echoes must see
# the configured loss and delay, with statistical tolerances.
swarm_add_net_test(net.links_loss10 120
  ${netns_swarm} --case links10 --loss-pct 10 --measure-links 1000 --run-dir ${SWARM_NET_RUNS}/links10)
swarm_add_net_test(net.links_loss20_delay50 120
  ${netns_swarm} --case links20 --loss-pct 20 --delay-ms 50 --jitter-ms 10 --measure-links 2000
  --run-dir ${SWARM_NET_RUNS}/links20)
# The default mission across 7 namespaces on one bridge.
swarm_add_net_test(net.multihost 660
  ${netns_swarm} --case plain --run-dir ${SWARM_NET_RUNS}/plain --domain-id 180 --timeout 600)
# The same with 10 % and 20 % packet loss on every link, with collective
# perception on (net_share.yaml): the map updates cross the lossy links too.
swarm_add_net_test(net.loss10 960
  ${netns_swarm} --case loss10 --loss-pct 10 --max-peer-waits 10 --expect-map-share
  --config ${CMAKE_CURRENT_LIST_DIR}/data/net_share.yaml --run-dir ${SWARM_NET_RUNS}/loss10 --domain-id 181 --timeout 900)
swarm_add_net_test(net.loss20 1260
  ${netns_swarm} --case loss20 --loss-pct 20 --max-peer-waits 10 --expect-map-share
  --config ${CMAKE_CURRENT_LIST_DIR}/data/net_share.yaml --run-dir ${SWARM_NET_RUNS}/loss20 --domain-id 182 --timeout 1200)
# 50 ms +- 10 ms on every link: a lockstep tick costs a round trip, so this
# flies the short out-and-back mission (3300 ticks) instead of the default.
swarm_add_net_test(net.delay50 1260
  ${netns_swarm} --case delay50 --delay-ms 50 --jitter-ms 10 --config ${CMAKE_CURRENT_LIST_DIR}/data/net_short.yaml
  --run-dir ${SWARM_NET_RUNS}/delay50 --domain-id 183 --timeout 1200)
# DDS Security: the default mission across the namespaces, a secure mission
# with the launcher while rogues publish, and rogue publishers alone.
swarm_add_net_test(net.secure_multihost 660
  ${netns_swarm} --case secure --secure ${SWARM_NET_RUNS}/secure_multihost/security
  --run-dir ${SWARM_NET_RUNS}/secure_multihost --domain-id 186 --timeout 600)
# DDS Security and 10 % loss on every link together (the short mission):
# while the governance wrapped every RTPS message (make_security.sh
# --rtps-protection SIGN or ENCRYPT) lost trajectories were not repaired and
# agents planned 170 ticks each without their peers'; none do now.
swarm_add_net_test(net.secure_loss10 660
  ${netns_swarm} --case secloss10 --loss-pct 10 --max-peer-waits 10
  --secure ${SWARM_NET_RUNS}/secure_loss10/security
  --config ${CMAKE_CURRENT_LIST_DIR}/data/net_short.yaml
  --run-dir ${SWARM_NET_RUNS}/secure_loss10 --domain-id 187 --timeout 600)
swarm_add_net_test(net.secure_mission 700
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/test_secure_mission.py --bin-dir ${CMAKE_BINARY_DIR}/bin
  --probe $<TARGET_FILE:swarm-security-probe>
  --run-dir ${SWARM_NET_RUNS}/secure_mission --domain-id 184)
swarm_add_net_test(net.secure_access 120
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/test_secure_access.py
  --probe $<TARGET_FILE:swarm-security-probe> --run-dir ${SWARM_NET_RUNS}/secure_access --domain-id 185)
