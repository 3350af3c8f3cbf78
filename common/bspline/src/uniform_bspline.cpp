#include "swarm/bspline/uniform_bspline.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::bspline {

UniformBSpline::UniformBSpline(int degree, double start_time_s, double knot_interval_s,
                               Eigen::Matrix3Xd control_points)
    : degree_(degree),
      start_time_s_(start_time_s),
      knot_interval_s_(knot_interval_s),
      basis_(degree),
      control_points_(std::move(control_points)) {
  const auto n = control_points_.cols();
  if (n <= degree || n > kMaxControlPoints) {
    throw std::invalid_argument(
        "B-spline of degree " + std::to_string(degree) + " needs " + std::to_string(degree + 1) +
        ".." + std::to_string(kMaxControlPoints) + " control points, got " + std::to_string(n));
  }
  if (!(knot_interval_s > 0.0) || !std::isfinite(knot_interval_s) || !std::isfinite(start_time_s)) {
    throw std::invalid_argument(
        "B-spline knot interval must be finite and > 0 and the start "
        "time finite");
  }
  if (!control_points_.allFinite()) {
    throw std::invalid_argument("B-spline control points must be finite");
  }
}

SegmentLocation UniformBSpline::locate(double t) const {
  const double u =
      std::clamp((t - start_time_s_) / knot_interval_s_, 0.0, static_cast<double>(segment_count()));
  const int segment = std::min(static_cast<int>(std::floor(u)), segment_count() - 1);
  return {segment, u - segment};
}

Eigen::Vector3d UniformBSpline::evaluate(double t, int order) const {
  if (empty()) return Eigen::Vector3d::Zero();
  const SegmentLocation where = locate(t);
  return evaluate_segment(where.segment, where.normalized, order);
}

Eigen::Vector3d UniformBSpline::evaluate_segment(int segment, double normalized, int order) const {
  const BasisWeights w = basis_.weights(normalized, order, knot_interval_s_);
  return control_points_.middleCols(segment, degree_ + 1) * w;
}

UniformBSpline UniformBSpline::derivative() const {
  if (degree_ < 2) throw std::invalid_argument("derivative() needs a spline of degree >= 2");
  const auto n = control_points_.cols();
  Eigen::Matrix3Xd q =
      (control_points_.rightCols(n - 1) - control_points_.leftCols(n - 1)) / knot_interval_s_;
  return UniformBSpline(degree_ - 1, start_time_s_, knot_interval_s_, std::move(q));
}

Eigen::Matrix3Xd control_points_from_state(int degree, double knot_interval_s,
                                           std::span<const Eigen::Vector3d> state) {
  if (static_cast<int>(state.size()) != degree) {
    throw std::invalid_argument("control_points_from_state: need " + std::to_string(degree) +
                                " derivatives (orders 0.." + std::to_string(degree - 1) +
                                "), got " + std::to_string(state.size()));
  }
  const SegmentBasis basis(degree);
  // Row r: weights of d^r/dt^r at s = 0 over the first `degree` points (the
  // last weight is zero for r < degree).
  Eigen::MatrixXd system(degree, degree);
  Eigen::MatrixXd rhs(degree, 3);
  for (int r = 0; r < degree; ++r) {
    system.row(r) = basis.weights(0.0, r, knot_interval_s).head(degree).transpose();
    rhs.row(r) = state[r].transpose();
  }
  const Eigen::MatrixXd points = system.partialPivLu().solve(rhs);
  return points.transpose();
}

}  // namespace swarm::bspline
