# swarm_exploredmap: OctoMap explored-area map (.bt) written by each agent and
# merged by the ground station (groundstation merge-maps), and compared
# leaf by leaf (groundstation map-diff). No DDS.
add_library(swarm_exploredmap STATIC
  src/background_inserter.cpp
  src/compare.cpp
  src/explored_map.cpp
  src/merge.cpp
)
target_include_directories(swarm_exploredmap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(swarm_exploredmap PUBLIC swarm_common octomap::octomap Eigen3::Eigen Threads::Threads)
swarm_target_settings(swarm_exploredmap)
