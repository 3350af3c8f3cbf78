# Swarm membership (issue 9): failure detection and central election, no DDS.
add_library(agent_membership STATIC src/swarm_membership.cpp)
target_include_directories(agent_membership PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(agent_membership PUBLIC swarm_common Eigen3::Eigen)
swarm_target_settings(agent_membership)
