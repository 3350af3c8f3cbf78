# Unit tests of common/dds (swarm_dds): sample validation, the RAII layer on a
# loopback domain, the message conversions (test_dds_convert*.cpp).
swarm_add_test(NAME test_common_validation SOURCES test_sample_validation.cpp test_liveliness_report.cpp
               LIBS swarm_dds LABELS unit)
swarm_add_test(NAME test_common_dds SOURCES test_dds_layer.cpp LIBS swarm_dds LABELS unit DDS)
swarm_add_test(NAME test_common_dds_convert SOURCES test_dds_convert.cpp test_dds_convert_link.cpp LIBS swarm_dds LABELS unit)
