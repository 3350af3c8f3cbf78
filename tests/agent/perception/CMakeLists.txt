# Unit tests of the perception core (agent_perception) and the explored-area
# map (swarm_exploredmap).

# Analytic cylinder world and depth renderer shared by tests and benchmarks.
add_library(perception_test_scene STATIC synthetic_scene.cpp)
target_include_directories(perception_test_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(perception_test_scene PUBLIC agent_perception Eigen3::Eigen)
swarm_target_settings(perception_test_scene)

swarm_add_test(NAME test_perception_esdf
  SOURCES test_distance_transform_1d.cpp test_esdf.cpp test_esdf_incremental.cpp
          test_rolling_window.cpp
  LIBS agent_perception
  LABELS unit)

swarm_add_test(NAME test_perception_integration
  SOURCES test_depth_integration.cpp
  LIBS agent_perception perception_test_scene
  LABELS unit)
target_compile_definitions(test_perception_integration PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

swarm_add_test(NAME test_perception_scene
  SOURCES test_synthetic_scene.cpp test_explored_map.cpp
  LIBS agent_perception perception_test_scene swarm_exploredmap
  LABELS unit)
target_compile_definitions(test_perception_scene PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# In simworld's paper world: simworld renders, the local map integrates,
# the ESDF is compared with the analytic distance.
swarm_add_test(NAME test_perception_paper_world
  SOURCES test_paper_world.cpp
  LIBS agent_perception simworld_core
  LABELS unit)

# Collective perception: peers' map updates into the local map.
swarm_add_test(NAME test_perception_map_fusion
  SOURCES test_map_fusion.cpp
  LIBS agent_perception perception_test_scene
  LABELS unit)

# Peers' voxels beyond the window held for it; the occupied log and provenance.
swarm_add_test(NAME test_perception_peer_hold
  SOURCES test_peer_hold.cpp
  LIBS agent_perception
  LABELS unit)
