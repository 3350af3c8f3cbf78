# swarm_membership: who is still in the swarm and who is central (failure
# detection and election), without DDS. The agents and the ground station's
# mission tracker apply the same rules.
add_library(swarm_membership STATIC src/swarm_membership.cpp)
target_include_directories(swarm_membership PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_membership PUBLIC swarm_common Eigen3::Eigen)
swarm_target_settings(swarm_membership)
