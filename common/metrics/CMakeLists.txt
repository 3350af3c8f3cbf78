# swarm_metrics: DESIGN.md's measured outcomes from a run's logs (formation
# and trajectory deviation, coverage raster, clearance, collisions, replan
# statistics). No DDS, no simulator: it reads logs.
add_library(swarm_metrics STATIC
  src/central_timeline.cpp
  src/clearance.cpp
  src/coverage_raster.cpp
  src/deviation_series.cpp
  src/mission_events.cpp
  src/mission_metrics.cpp
  src/poi_arrivals.cpp
  src/polyline_distance.cpp
  src/replan_log.cpp
  src/statistics.cpp
)
target_include_directories(swarm_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_metrics PUBLIC swarm_truthlog swarm_membership swarm_formation swarm_common
                      Eigen3::Eigen)
swarm_target_settings(swarm_metrics)
