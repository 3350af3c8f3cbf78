# Fixtures shared by the unit tests of several libraries (header only).
add_library(swarm_test_support INTERFACE)
target_include_directories(swarm_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_test_support INTERFACE swarm_common)
