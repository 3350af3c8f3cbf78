swarm_add_test(NAME test_common_config SOURCES test_config.cpp test_scenario.cpp test_process_usage.cpp
               test_sim_event.cpp
               LIBS swarm_common LABELS unit)
swarm_add_test(NAME test_common_validation SOURCES test_sample_validation.cpp test_liveliness_report.cpp
               LIBS swarm_dds LABELS unit)
swarm_add_test(NAME test_common_dds SOURCES test_dds_layer.cpp LIBS swarm_dds LABELS unit DDS)
swarm_add_test(NAME test_common_dds_convert SOURCES test_dds_convert.cpp LIBS swarm_dds LABELS unit)
add_subdirectory(formation)
add_subdirectory(world)
