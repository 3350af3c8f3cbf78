# Unit tests of common/: swarm_common here, one folder per library below.
swarm_add_test(NAME test_common_config SOURCES test_config.cpp test_scenario.cpp test_process_usage.cpp
               test_sim_event.cpp test_shutdown.cpp
               LIBS swarm_common LABELS unit)
add_subdirectory(dds)
add_subdirectory(bspline)
add_subdirectory(formation)
add_subdirectory(world)
add_subdirectory(vehicle)
add_subdirectory(truthlog)
add_subdirectory(metrics)
add_subdirectory(membership)
add_subdirectory(trajectory)
add_subdirectory(mapshare)
