# swarm_formation: formation shapes (slot offsets, the slot rule) and the
# formation similarity metric (normalized Laplacian, paper Eq. 1) with its
# analytic gradient. Shared by the agent, simworld, the ground station and the
# evaluation. Pure math, no DDS.
add_library(swarm_formation STATIC
  src/formation_shape.cpp
  src/laplacian_similarity.cpp
)
target_include_directories(swarm_formation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_formation PUBLIC swarm_common Eigen3::Eigen)
swarm_target_settings(swarm_formation)
