// Safe fallback when no acceptable plan is found: brake to hover along the
// path already being flown (it was checked when it was accepted), with
// continuity to the current state. The next replan retries normally.
#pragma once

#include <Eigen/Core>
#include <span>

#include "swarm/bspline/uniform_bspline.hpp"
#include "swarm/planner/planner_params.hpp"

namespace swarm::planner {

// A spline of the planner's layout starting at now_s whose first `degree`
// control points are fixed_points (continuity) and whose remainder follows
//   q(t) = current(now + sigma(t - now)),  sigma(u) = u - u^2 / (2 T_b) for
//   u <= T_b, T_b / 2 after,  T_b = |v0| / brake_deceleration,
// i.e. the current path re-timed to decelerate uniformly to rest (the
// position stays on the path; the speed falls linearly). Without a current
// trajectory the path is the straight line p0 + v0 sigma(u).
bspline::UniformBSpline brake_trajectory(const bspline::UniformBSpline* current, double now_s,
                                         const Eigen::Vector3d& position,
                                         const Eigen::Vector3d& velocity,
                                         const Eigen::Matrix3Xd& fixed_points,
                                         const PlannerParams& params);

}  // namespace swarm::planner
