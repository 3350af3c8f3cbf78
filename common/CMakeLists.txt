# swarm_common: shared code without DDS (config, logging, clock, geometry).
add_library(swarm_common STATIC
  src/config.cpp
)
target_include_directories(swarm_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_common PUBLIC Eigen3::Eigen yaml-cpp spdlog::spdlog)
swarm_target_settings(swarm_common)

# Formation similarity metric (normalized Laplacian, paper Eq. 1).
add_subdirectory(formation)
# Ground-truth log format shared by simworld (writer) and evaluation (reader).
add_subdirectory(truthlog)
