# groundstation_core: mission planning without DDS (POI input, fleet
# database, swarm selection, cost tables, PC-TSP-TW solver on CBC) and the
# tracker of a mission in flight (POI arrivals, member failures), the live
# explored map fused from the swarm's map updates.
add_library(groundstation_core STATIC
  src/benchmark_io.cpp
  src/clustering.cpp
  src/command_sequence.cpp
  src/cost_tables.cpp
  src/dssr_bound.cpp
  src/fleet.cpp
  src/fleet_database.cpp
  src/fleet_mission.cpp
  src/heuristic.cpp
  src/hierarchical_planner.cpp
  src/live_explored_map.cpp
  src/milp_solver.cpp
  src/mission_tracker.cpp
  src/planner.cpp
  src/planning_problem.cpp
  src/poi_csv.cpp
  src/poi_yaml.cpp
  src/reachability.cpp
  src/route.cpp
  src/swarm_selection.cpp
  src/text_file.cpp
  src/tour_evaluation.cpp
  src/tour_improvement.cpp
  src/tour_timing.cpp
)
target_include_directories(groundstation_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(groundstation_core
  PUBLIC swarm_trajectory swarm_common swarm_membership swarm_metrics swarm_exploredmap swarm_mapshare
         Eigen3::Eigen spdlog::spdlog
  PRIVATE PkgConfig::CBC SQLite::SQLite3)
swarm_target_settings(groundstation_core)
