# agent_perception: depth frames -> rolling log-odds occupancy window -> exact
# incremental ESDF with interpolated distance/gradient queries. No DDS.
add_library(agent_perception STATIC
  src/perception_params.cpp
  src/window_geometry.cpp
  src/occupancy_grid.cpp
  src/depth_image.cpp
  src/depth_integrator.cpp
  src/distance_transform_1d.cpp
  src/esdf.cpp
  src/local_map.cpp
  src/peer_mask.cpp
  src/map_share.cpp
  src/peer_hold.cpp
  src/map_provenance.cpp
)
target_include_directories(agent_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(agent_perception PUBLIC swarm_common swarm_mapshare Eigen3::Eigen)
swarm_target_settings(agent_perception)
