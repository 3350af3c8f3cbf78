# swarm_formation: formation similarity metric (normalized Laplacian, paper
# Eq. 1) and its analytic gradient. Pure math, no DDS.
add_library(swarm_formation STATIC
  src/laplacian_similarity.cpp
)
target_include_directories(swarm_formation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_formation PUBLIC Eigen3::Eigen)
swarm_target_settings(swarm_formation)
