// Spline fixtures shared by the planner's unit tests.
#pragma once

#include <Eigen/Core>

#include "swarm/bspline/uniform_bspline.hpp"

namespace swarm::planner::testing {

// A constant-velocity line from `start` at `t0`: a cubic spline with equally
// spaced control points.
inline bspline::UniformBSpline straight_spline(const Eigen::Vector3d& start,
                                               const Eigen::Vector3d& v, double t0,
                                               int segments = 8, double dt = 0.4) {
  Eigen::Matrix3Xd points(3, segments + 3);
  for (int i = 0; i < segments + 3; ++i) points.col(i) = start + v * (i - 1) * dt;
  return bspline::UniformBSpline(3, t0, dt, points);
}

}  // namespace swarm::planner::testing
