#include "swarm/bspline/fitting.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

namespace swarm::bspline {
namespace {

bool layout_valid(const SplineLayout& layout) {
  return layout.degree >= kMinDegree && layout.degree <= kMaxDegree &&
         layout.control_point_count > layout.degree &&
         layout.control_point_count <= kMaxControlPoints && layout.knot_interval_s > 0.0 &&
         std::isfinite(layout.knot_interval_s) && std::isfinite(layout.start_time_s);
}

}  // namespace

std::optional<Eigen::Matrix3Xd> fit_control_points(
    const SplineLayout& layout, std::span<const double> times,
    const Eigen::Ref<const Eigen::Matrix3Xd>& samples,
    const Eigen::Ref<const Eigen::Matrix3Xd>& fixed_prefix) {
  if (!layout_valid(layout)) return std::nullopt;
  const int n = layout.control_point_count;
  const int fixed = static_cast<int>(fixed_prefix.cols());
  const int free_count = n - fixed;
  const int sample_count = static_cast<int>(times.size());
  if (fixed > n || samples.cols() != sample_count || !samples.allFinite() ||
      !fixed_prefix.allFinite()) {
    return std::nullopt;
  }
  if (free_count == 0) return Eigen::Matrix3Xd(fixed_prefix);
  if (sample_count < free_count) return std::nullopt;

  const SegmentBasis basis(layout.degree);
  const int segments = n - layout.degree;
  // Collocation: row k holds the basis weights of sample k over all points.
  Eigen::MatrixXd collocation = Eigen::MatrixXd::Zero(sample_count, n);
  for (int k = 0; k < sample_count; ++k) {
    if (!std::isfinite(times[k])) return std::nullopt;
    const double u = std::clamp((times[k] - layout.start_time_s) / layout.knot_interval_s, 0.0,
                                static_cast<double>(segments));
    const int segment = std::min(static_cast<int>(std::floor(u)), segments - 1);
    collocation.block(k, segment, 1, layout.degree + 1) =
        basis.weights(u - segment, 0, layout.knot_interval_s).transpose();
  }
  // Move the fixed points' contribution to the right-hand side.
  Eigen::MatrixXd rhs = samples.transpose();
  if (fixed > 0) rhs -= collocation.leftCols(fixed) * fixed_prefix.transpose();
  const Eigen::MatrixXd free_columns = collocation.rightCols(free_count);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(free_columns);
  // Relative pivot threshold: collocation weights are O(1), so 1e-10 marks a
  // column the samples do not see.
  constexpr double kRankThreshold = 1e-10;
  qr.setThreshold(kRankThreshold);
  if (qr.rank() < free_count) return std::nullopt;
  const Eigen::MatrixXd free_points = qr.solve(rhs);

  Eigen::Matrix3Xd points(3, n);
  if (fixed > 0) points.leftCols(fixed) = fixed_prefix;
  points.rightCols(free_count) = free_points.transpose();
  return points;
}

std::optional<UniformBSpline> fit_spline(const SplineLayout& layout,
                                         const std::function<Eigen::Vector3d(double)>& reference,
                                         int samples_per_segment,
                                         const Eigen::Ref<const Eigen::Matrix3Xd>& fixed_prefix) {
  if (!layout_valid(layout) || samples_per_segment < 2) return std::nullopt;
  const int segments = layout.control_point_count - layout.degree;
  const int count = segments * (samples_per_segment - 1) + 1;
  std::vector<double> times(count);
  Eigen::Matrix3Xd samples(3, count);
  const double step = layout.knot_interval_s / (samples_per_segment - 1);
  for (int k = 0; k < count; ++k) {
    times[k] = layout.start_time_s + k * step;
    samples.col(k) = reference(times[k]);
  }
  auto points = fit_control_points(layout, times, samples, fixed_prefix);
  if (!points) return std::nullopt;
  return UniformBSpline(layout.degree, layout.start_time_s, layout.knot_interval_s,
                        std::move(*points));
}

}  // namespace swarm::bspline
