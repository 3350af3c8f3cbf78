#include "swarm/flight/late_takeoff.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::agent {

bool takeoff_is_late(double mission_time_s, double control_dt_s) {
  // EXECUTE takes effect at the first tick at or after its effective time,
  // so a normal take-off enters within one tick of mission time zero.
  constexpr double kTimeTolerance = 1e-9;  // s, rounding of sim times
  return mission_time_s > control_dt_s + kTimeTolerance;
}

Eigen::Vector3d late_takeoff_climb_target(const Eigen::Vector3d& body, double ground_z_m,
                                          double cruise_altitude_m) {
  return {body.x(), body.y(), ground_z_m + cruise_altitude_m};
}

bspline::UniformBSpline sampled_cubic_bspline(const std::function<Eigen::Vector3d(double)>& path,
                                              double t0_s, double t1_s, double knot_interval_s) {
  constexpr int kDegree = 3;
  const double span = std::max(t1_s - t0_s, 0.0);
  // Segments of the domain; control points = segments + degree.
  // Two segments past t1 put the last three control points on the path's
  // end, so the spline ends exactly there and holds it (rest-to-rest moves).
  constexpr int kHoldSegments = kDegree - 1;
  const int max_segments = bspline::kMaxControlPoints - kDegree;
  double h = knot_interval_s;
  int segments = std::max(1, static_cast<int>(std::ceil(span / h - 1e-9))) + kHoldSegments;
  if (segments > max_segments) {
    segments = max_segments;
    h = span / (segments - kHoldSegments);
  }
  Eigen::Matrix3Xd points(3, segments + kDegree);
  for (int j = 0; j < points.cols(); ++j) points.col(j) = path(t0_s + (j - 1) * h);
  return bspline::UniformBSpline(kDegree, t0_s, h, std::move(points));
}

}  // namespace swarm::agent
