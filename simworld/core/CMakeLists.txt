# simworld_core: the simulator without DDS (physics, worlds, depth camera,
# collisions, failsafe). The DDS node in ../node wires it to topics.
add_library(simworld_core STATIC
  src/depth_renderer.cpp
  src/failsafe_controller.cpp
  src/forest_generator.cpp
  src/multirotor_model.cpp
  src/obstacle_map.cpp
  src/seeded_random.cpp
  src/simulation.cpp
  src/simulation_params.cpp
  src/tick_walls.cpp
  src/truth_records.cpp
)
target_include_directories(simworld_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(simworld_core PUBLIC swarm_common swarm_vehicle swarm_truthlog swarm_world Eigen3::Eigen)
swarm_target_settings(simworld_core)
