# swarm_world: the static world (ground, bounds, home, obstacles, keep-out
# discs) and its YAML file format. simworld simulates it; the evaluation
# draws it and measures clearance against it. No DDS.
add_library(swarm_world STATIC
  src/world_spec.cpp
)
target_include_directories(swarm_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_world PUBLIC swarm_common Eigen3::Eigen)
swarm_target_settings(swarm_world)
