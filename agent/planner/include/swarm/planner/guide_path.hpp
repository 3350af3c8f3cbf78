// A collision-free guide for the optimizer's initial guess.
//
// The local cost is non-convex: when the global reference (planned without
// obstacles) runs straight through a tree, the straight initial guesses put
// the trajectory on both sides of it at once and L-BFGS settles in a local
// minimum that still touches the trunk, the check rejects it, the UAV brakes
// and repeats (the paper's forest showed ~700 such brakes in a row). Guided
// optimizers (Fast-Planner's kinodynamic search, EGO-Planner's A* repair)
// start from a path that already goes around. This one is a plain A* over a
// horizontal grid at the start's altitude (the forest is made of vertical
// trunks; the altitude term keeps the plan near the reference's z anyway),
// with cells free where the distance field gives at least `clearance_m`,
// followed by line-of-sight shortcutting.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/planner/distance_field.hpp"

namespace swarm::planner {

struct GuideParams {
  bool enabled = true;
  double resolution_m = 0.2;   // grid cell edge [m] (2 ESDF voxels)
  double clearance_m = 0.6;    // free cells keep this distance [m] (check distance + margin)
  double margin_m = 3.0;       // grid extends this far beyond start and goal [m]
  int max_expansions = 20000;  // A* node budget (a 16 m x 12 m grid has 4800 cells)
  // When the goal is blocked or unreachable, the path ends at the reachable
  // cell nearest the goal if that is at least this much nearer than the
  // start [m]; otherwise there is no path.
  double min_progress_m = 1.0;
  void load(const ConfigNode& node);
};

// Polyline from start to goal (both included) keeping params.clearance_m.
// When the goal is blocked (inside the clearance) or unreachable within the
// grid and budget, the polyline ends instead at the reachable cell nearest the
// goal, if that brings the UAV params.min_progress_m nearer; otherwise there
// is nothing. A goal behind a cluster of trunks, or inside an obstacle's
// clearance, must still yield a way round: without one every replan aims
// at the blocked goal and brakes. The start may lie inside the
// clearance (a UAV close to a trunk): cells at least as clear as the start
// count as free, so the path leads out.
std::optional<std::vector<Eigen::Vector3d>> find_guide_path(const DistanceField& field,
                                                            const Eigen::Vector3d& start,
                                                            const Eigen::Vector3d& goal,
                                                            const GuideParams& params);

// Point at arc length fraction s in [0, 1] of a polyline.
Eigen::Vector3d point_along(const std::vector<Eigen::Vector3d>& polyline, double s);
double polyline_length(const std::vector<Eigen::Vector3d>& polyline);

// Whether the straight segment keeps `clearance_m` (sampled every `step_m`).
bool segment_clear(const DistanceField& field, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double clearance_m, double step_m);

}  // namespace swarm::planner
