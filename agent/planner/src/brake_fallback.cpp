#include "swarm/planner/brake_fallback.hpp"

#include <algorithm>
#include <vector>

#include "swarm/bspline/fitting.hpp"

namespace swarm::planner {
namespace {

// Below this speed the UAV is treated as hovering already [m/s].
constexpr double kHoverSpeed = 1e-3;

}  // namespace

bspline::UniformBSpline brake_trajectory(const bspline::UniformBSpline* current, double now_s,
                                         const Eigen::Vector3d& position,
                                         const Eigen::Vector3d& velocity,
                                         const Eigen::Matrix3Xd& fixed_points,
                                         const PlannerParams& params) {
  const int degree = params.spline.degree;
  const int segments = params.spline.segment_count;
  const double dt = params.spline.knot_interval_s;
  const double speed = velocity.norm();
  const double brake_time = std::max(speed, kHoverSpeed) / params.fallback.brake_deceleration_mps2;
  const bool along_current = current && !current->empty();

  auto braked = [&](double t) -> Eigen::Vector3d {
    const double u = std::clamp(t - now_s, 0.0, brake_time);
    const double sigma = u - u * u / (2.0 * brake_time);
    if (along_current) return current->evaluate(now_s + sigma);
    return position + velocity * sigma;
  };

  bspline::SplineLayout layout{degree, now_s, dt, segments + degree};
  // Samples at the midpoints and knots of every segment: 2 per segment
  // determine the free points.
  constexpr int kSamplesPerSegment = 4;
  const int count = segments * kSamplesPerSegment + 1;
  std::vector<double> times(count);
  Eigen::Matrix3Xd samples(3, count);
  for (int k = 0; k < count; ++k) {
    times[k] = now_s + k * dt / kSamplesPerSegment;
    samples.col(k) = braked(times[k]);
  }
  auto points = bspline::fit_control_points(layout, times, samples, fixed_points);
  if (!points) {
    // Cannot happen for a valid layout (the samples determine the points);
    // hold the position rather than return nothing.
    points = Eigen::Matrix3Xd(3, segments + degree);
    points->leftCols(degree) = fixed_points;
    points->rightCols(segments).colwise() = position;
  }
  // End exactly at rest: the last segment's points coincide.
  const Eigen::Vector3d rest = braked(now_s + brake_time);
  const int n = segments + degree;
  const int first_rest = std::max(degree, n - degree - 1);
  points->middleCols(first_rest, n - first_rest).colwise() = rest;
  return bspline::UniformBSpline(degree, now_s, dt, std::move(*points));
}

}  // namespace swarm::planner
