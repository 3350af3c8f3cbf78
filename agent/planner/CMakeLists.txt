# agent_planner: the local B-spline planner of the paper's Sec. III-C (cost
# terms Eq. 1-6 with analytic gradients, L-BFGS, result check, brake
# fallback, replan trigger, stale-peer rule). No DDS: the agent node calls
# LocalPlanner::replan and publishes the result.
add_library(agent_planner STATIC
  src/planner_params.cpp
  src/distance_field.cpp
  src/peer_prediction.cpp
  src/lbfgs.cpp
  src/planning_cost.cpp
  src/trajectory_check.cpp
  src/brake_fallback.cpp
  src/guide_path.cpp
  src/local_planner.cpp
)
target_include_directories(agent_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# agent_perception only for the header-only EsdfDistanceField adapter;
# agent_core for the reference adapters (FormationFrame, PiecewisePolynomial).
target_link_libraries(agent_planner PUBLIC swarm_bspline swarm_formation swarm_common
  agent_core agent_perception Eigen3::Eigen)
swarm_target_settings(agent_planner)
