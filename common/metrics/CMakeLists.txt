# swarm_metrics: DESIGN.md's measured outcomes from a run's logs.
add_library(swarm_metrics STATIC src/mission_metrics.cpp)
target_include_directories(swarm_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_metrics PUBLIC swarm_truthlog Eigen3::Eigen)
swarm_target_settings(swarm_metrics)
